// io/files.hpp - writing the tools' output files: a whole file at once
// through a temporary file and a rename, a directory checked before many
// files go into it, and text escaped for XML (the SVG figures and the VTK
// collections are both XML).
//
// Used by the plot and view writers (plot/, io/vtk) and the CLI. The CLI's
// -o FILE goes through app/output.hpp instead, which also streams into
// special files (FIFO, device, fd link).
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <string_view>

namespace vlmfig::io {

// A new file created for writing beside `target`, never an existing one:
// TARGETNAME + tag + "." + PID + "." + 8 random characters, opened with
// O_CREAT|O_EXCL|O_NOFOLLOW (a planted file or symbolic link under that name
// is never written through; another name is tried). TARGETNAME is cut so
// that the name stays within 255 bytes (NAME_MAX), so a legal target name
// always has a temporary. Throws std::runtime_error naming the target and
// errno's reason.
struct TemporaryFile {
  int fd = -1;
  std::string path;
};
TemporaryFile create_temporary(const std::string& target, std::string_view tag, mode_t mode);
// Writes all of `text` to `fd` (EINTR retried); false, errno set, on failure.
bool write_all(int fd, std::string_view text);
// The part of every create_temporary(target, tag, ...) name before the PID
// (the directory included): for removing the temporaries of killed runs.
std::string temporary_prefix(const std::string& target, std::string_view tag);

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
