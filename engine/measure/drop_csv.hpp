// Per-drop records as CSV, columns straight from drop_columns. The first line is the header and
// nothing else, so that Python's csv module, pandas and R read the file without options; the
// names carry the SI units (_s, _deg, _kg, _m) and the rest are counts or 0/1 flags.
#pragma once

#include <cstdio>

#include "engine/measure/drop_record.hpp"

namespace sandpile {

void write_drop_csv_header(std::FILE* out);
void write_drop_csv_row(std::FILE* out, const DropRecord& r);

}  // namespace sandpile
