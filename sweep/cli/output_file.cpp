#include "sweep/cli/output_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <streambuf>
#include <system_error>

namespace sandpile::cli {

namespace {

// Temporary files to remove if a signal ends the process before they were committed. A fixed
// table of atomic pointers, because a signal handler may neither lock nor allocate; a command
// has at most a handful of outputs open at once.
constexpr int max_registered = 32;
std::array<std::atomic<const char*>, max_registered> registered{};

constexpr std::array<int, 3> cleanup_signals{SIGINT, SIGTERM, SIGHUP};
std::array<struct sigaction, cleanup_signals.size()> previous{};

// Removes the temporary files, then does what the signal did before: another handler's work
// (a read interrupted, sweep/store/read_interrupt.hpp), or the default action.
extern "C" void remove_temporaries(int signal) {
  for (auto& slot : registered) {
    if (const char* name = slot.load()) ::unlink(name);
  }
  for (std::size_t k = 0; k < cleanup_signals.size(); ++k) {
    const struct sigaction& before = previous[k];
    if (cleanup_signals[k] != signal) continue;
    if (!(before.sa_flags & SA_SIGINFO) && before.sa_handler != SIG_DFL &&
        before.sa_handler != SIG_IGN && before.sa_handler != nullptr) {
      before.sa_handler(signal);
      return;
    }
    if (before.sa_handler == SIG_IGN) return;
  }
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

void install_cleanup_handlers() {
  static const bool installed = [] {
    for (std::size_t k = 0; k < cleanup_signals.size(); ++k) {
      struct sigaction action {};
      action.sa_handler = remove_temporaries;
      sigemptyset(&action.sa_mask);
      ::sigaction(cleanup_signals[k], &action, &previous[k]);
    }
    return true;
  }();
  (void)installed;
}

int register_temporary(const char* name) {
  install_cleanup_handlers();
  for (int k = 0; k < max_registered; ++k) {
    const char* empty = nullptr;
    if (registered[static_cast<std::size_t>(k)].compare_exchange_strong(empty, name)) return k;
  }
  return -1;  // more at once than the table holds: still removed on every path but a signal
}

void unregister_temporary(int slot) {
  if (slot >= 0) registered[static_cast<std::size_t>(slot)].store(nullptr);
}

// The file a write to `path` must replace: the end of a chain of symbolic links.
std::filesystem::path resolved_target(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_symlink(path, ec)) return path;
  const std::filesystem::path end = std::filesystem::weakly_canonical(path, ec);
  return ec ? path : end;
}

// .drops.sandpile-1234-0.csv beside drops.csv: hidden, named for whoever finds one, and with
// the target's extension for writers that choose their format by it.
std::filesystem::path temporary_name(const std::filesystem::path& target) {
  static std::atomic<int> counter{0};
  const std::string name = fmt::format(".{}.sandpile-{}-{}{}", target.stem().string(), ::getpid(),
                                       counter++, target.extension().string());
  return target.parent_path() / name;
}

}  // namespace

// stdio underneath, with the reason of the first failed write kept (errno is gone by the time
// the stream is checked).
struct OutputFile::Buffer : std::streambuf {
  std::FILE* file;
  int first_error = 0;
  explicit Buffer(std::FILE* f) : file(f) {}
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    const char ch = traits_type::to_char_type(c);
    return xsputn(&ch, 1) == 1 ? c : traits_type::eof();
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    const std::size_t written = std::fwrite(s, 1, static_cast<std::size_t>(n), file);
    if (written != static_cast<std::size_t>(n) && first_error == 0) first_error = errno;
    return static_cast<std::streamsize>(written);
  }
};

OutputFile::OutputFile(const std::string& path, Kind kind) : path_(path) {
  if (path.empty() || path == "-") {
    if (kind == Kind::by_path)
      throw std::runtime_error("this output must be a file; standard output cannot take it");
    file_ = stdout;
    standard_output_ = true;
    return;
  }
  target_ = resolved_target(path);
  mode_t mode = 0666;  // less the umask, as for any new file
  if (struct stat existing{}; ::stat(target_.c_str(), &existing) == 0) {
    if ((S_ISCHR(existing.st_mode) || S_ISFIFO(existing.st_mode)) && kind == Kind::stream) {
      // A device or pipe (-o /dev/null, a named pipe) holds no file to lose: written in place.
      const int fd = ::open(target_.c_str(), O_WRONLY | O_CLOEXEC);
      if (fd < 0 || (file_ = ::fdopen(fd, "wb")) == nullptr) {
        const std::string reason = std::strerror(errno);
        if (fd >= 0) ::close(fd);
        throw std::runtime_error(fmt::format("cannot write '{}': {}", path, reason));
      }
      return;
    }
    if (!S_ISREG(existing.st_mode))
      throw std::runtime_error(
          fmt::format("cannot write '{}': it exists and is not a regular "
                      "file; nothing was written",
                      path));
    mode = existing.st_mode & 07777;  // a replaced file keeps its permissions
  }
  temp_ = temporary_name(target_);
  const int fd = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
  if (fd < 0) {
    const std::string reason = std::strerror(errno);
    temp_.clear();
    throw std::runtime_error(fmt::format("cannot write '{}': {}", path, reason));
  }
  registration_ = register_temporary(temp_.c_str());
  if (kind == Kind::by_path) {
    ::close(fd);
    return;
  }
  file_ = ::fdopen(fd, "wb");
  if (file_ == nullptr) {
    ::close(fd);
    fail(std::strerror(errno));
  }
}

OutputFile::~OutputFile() {
  if (file_ != nullptr && file_ != stdout) std::fclose(file_);
  if (!temp_.empty()) {
    std::error_code ignored;
    std::filesystem::remove(temp_, ignored);
    unregister_temporary(registration_);
  }
}

std::ostream& OutputFile::stream() {
  if (!stream_) {
    buffer_ = std::make_unique<Buffer>(file_);
    stream_ = std::make_unique<std::ostream>(buffer_.get());
  }
  return *stream_;
}

void OutputFile::fail(const std::string& reason) {
  if (file_ != nullptr && file_ != stdout) std::fclose(file_);
  file_ = nullptr;
  std::error_code ignored;
  std::filesystem::remove(temp_, ignored);
  unregister_temporary(registration_);
  temp_.clear();
  throw std::runtime_error(
      fmt::format("cannot write '{}': {}; it was left as it was", path_, reason));
}

std::string OutputFile::display_name() const {
  return standard_output_ ? std::string("standard output") : fmt::format("'{}'", path_);
}

void OutputFile::flush() {
  if (stream_) stream_->flush();
  errno = 0;
  if (std::fflush(file_) == 0 && std::ferror(file_) == 0) return;
  int reason = errno;
  if (reason == 0 && buffer_) reason = buffer_->first_error;
  if (standard_output_) {
    // Said here with its reason; finish_command need not say it again without one.
    std::clearerr(file_);
    throw std::runtime_error(
        fmt::format("cannot write standard output: {}; what it shows is "
                    "incomplete",
                    reason != 0 ? std::strerror(reason) : "a write failed"));
  }
  fail(reason != 0 ? std::strerror(reason) : "a write failed");
}

void OutputFile::commit() {
  if (standard_output_) {
    flush();
    return;
  }
  if (stream_) stream_->flush();
  if (file_ != nullptr) {
    errno = 0;
    const bool flushed = std::fflush(file_) == 0;
    int reason = flushed ? 0 : errno;
    if (reason == 0 && buffer_) reason = buffer_->first_error;
    const bool failed = !flushed || std::ferror(file_) != 0;
    if (!failed && !temp_.empty() && ::fsync(::fileno(file_)) != 0) reason = errno;
    const int closed = std::fclose(file_);
    file_ = nullptr;
    if (closed != 0 && reason == 0) reason = errno;
    if (failed || closed != 0 || reason != 0)
      fail(reason != 0 ? std::strerror(reason) : "a write failed");
  }
  if (temp_.empty()) return;  // a device or pipe, written in place
  if (::rename(temp_.c_str(), target_.c_str()) != 0) fail(std::strerror(errno));
  unregister_temporary(registration_);
  temp_.clear();
}

std::string with_target_name(std::string message, const OutputFile& output) {
  const std::string temp = output.write_path().string();
  if (temp.empty()) return message;
  for (std::size_t at = message.find(temp); at != std::string::npos;
       at = message.find(temp, at + output.path().size()))
    message.replace(at, temp.size(), output.path());
  return message;
}

}  // namespace sandpile::cli
