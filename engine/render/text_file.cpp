// stdio-based whole-file reads and writes: stdio reports errno, which iostreams hide.
#include "engine/render/text_file.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <utility>

#include <fmt/format.h>
#include <fmt/std.h>

namespace sandpile::render {
namespace {

struct CloseFile {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, CloseFile>;

RenderError os_error(std::string_view verb, const std::filesystem::path& file, int err) {
  return RenderError{fmt::format("cannot {} {}: {}", verb, file, std::strerror(err))};
}

constexpr std::array<std::pair<char, std::string_view>, 5> xml_entities{
    {{'&', "&amp;"}, {'<', "&lt;"}, {'>', "&gt;"}, {'"', "&quot;"}, {'\'', "&apos;"}}};

std::optional<RenderError> put_text(const std::filesystem::path& file, std::string_view text,
                                    const char* mode) {
  File f{std::fopen(file.c_str(), mode)};
  if (!f) return os_error("write", file, errno);
  if (std::fwrite(text.data(), 1, text.size(), f.get()) != text.size())
    return os_error("write", file, errno);
  // fclose flushes; a full disk shows up only here.
  if (std::fclose(f.release()) != 0) return os_error("write", file, errno);
  return std::nullopt;
}

}  // namespace

std::optional<RenderError> write_text_file(const std::filesystem::path& file,
                                           std::string_view text) {
  return put_text(file, text, "wb");
}

std::optional<RenderError> append_text_file(const std::filesystem::path& file,
                                            std::string_view text) {
  return put_text(file, text, "ab");
}

std::variant<std::string, RenderError> read_text_file(const std::filesystem::path& file) {
  File f{std::fopen(file.c_str(), "rb")};
  if (!f) return os_error("read", file, errno);
  std::string text;
  std::array<char, 1 << 16> chunk;
  while (const std::size_t got = std::fread(chunk.data(), 1, chunk.size(), f.get())) {
    text.append(chunk.data(), got);
  }
  if (std::ferror(f.get())) return os_error("read", file, errno);
  return text;
}

std::string xml_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto* entity = std::find_if(xml_entities.begin(), xml_entities.end(),
                                      [c](const auto& e) { return e.first == c; });
    if (entity != xml_entities.end()) {
      out += entity->second;
    } else {
      out += c;
    }
  }
  return out;
}

std::string xml_unescape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    bool replaced = false;
    if (text[i] == '&') {
      for (const auto& [c, entity] : xml_entities) {
        if (text.substr(i).starts_with(entity)) {
          out += c;
          i += entity.size();
          replaced = true;
          break;
        }
      }
    }
    if (!replaced) out += text[i++];
  }
  return out;
}

}  // namespace sandpile::render
