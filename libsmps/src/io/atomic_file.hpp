#pragma once
// Writes a whole file through a temporary next to it and a rename, so that a
// reader (ParaView, a script polling run.json) never sees a partial file.
#include <filesystem>
#include <string_view>

namespace smps::io_detail {

// Throws std::runtime_error naming the file and the reason.
void write_file_atomically(const std::filesystem::path& file, std::string_view content);

}  // namespace smps::io_detail
