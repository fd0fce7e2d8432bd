// io/files.hpp - writing the tools' output files: a whole file at once
// through a temporary file and a rename, a directory checked before many
// files go into it, and text escaped for XML (the SVG figures and the VTK
// collections are both XML).
//
// Used by the plot and view writers (plot/, io/vtk) and the CLI. The CLI's
// -o FILE goes through app/output.hpp instead, which also streams into
// special files (FIFO, device, fd link).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace vlmfig::io {

// Writes `text` to `path` through a temporary file in the same directory
// and a rename (no partial file on failure). Throws std::runtime_error
// naming the path.
void write_file_atomic(const std::filesystem::path& path, const std::string& text);
// Creates `dir` if needed and checks it accepts a file; throws
// std::runtime_error naming the directory and the reason.
void require_writable_directory(const std::filesystem::path& dir);

// Text for XML character data or a quoted attribute: < > & " ' escaped,
// control characters other than newline and tab (not allowed in XML 1.0)
// replaced by a space.
std::string xml_escape(std::string_view s);

}  // namespace vlmfig::io
