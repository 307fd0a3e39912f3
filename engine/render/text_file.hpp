// Whole-file text I/O with errors that name the file and the OS reason, shared by the VTK
// writer and reader so neither repeats the errno handling.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "engine/render/render_error.hpp"

namespace sandpile::render {

std::optional<RenderError> write_text_file(const std::filesystem::path& file,
                                           std::string_view text);
// Adds text at the end of file (creating it), for series of frames in one file.
std::optional<RenderError> append_text_file(const std::filesystem::path& file,
                                            std::string_view text);

std::variant<std::string, RenderError> read_text_file(const std::filesystem::path& file);

// XML attribute values: & < > " and ' as entities, and back.
std::string xml_escape(std::string_view text);
std::string xml_unescape(std::string_view text);

}  // namespace sandpile::render
