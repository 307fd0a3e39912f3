// Output files named on the command line: a missing parent folder is made, since a user who asks
// for results/today/drops.csv means the folder too; one that cannot be made is named.
#pragma once

#include <string>

namespace sandpile::cli {

// Creates the folders above path that do not exist yet; "-" (stdout) and a bare file name need
// none. Throws std::runtime_error naming the folder and the system's reason.
void make_parent_folders(const std::string& path);

}  // namespace sandpile::cli
