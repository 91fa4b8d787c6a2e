// io/files: the only place Canopy opens a file by name, for reading or
// writing, and what it promises about both (docs/security.md).
//
// Reading: only regular files are read. The file is opened without blocking
// and checked with fstat before a byte is read, so a FIFO, a device or a
// folder named as an input is refused at once instead of hanging the
// program or reading forever. Files are bounded in size before they are read.
//
// Writing, where the output goes by what the path names:
//   "-"                        standard output;
//   ""                         refused: the path is empty;
//   a missing file             a new file (mode 0666 less the umask);
//   a regular file             replaced atomically: the bytes go to a new file
//                              with an unpredictable name, created exclusively
//                              (never through a link) in the same folder, and
//                              that is renamed over the target, so a crash or
//                              a full disk never leaves a half-written or
//                              clobbered image. The target keeps its mode
//                              (and, for root, its owner). A target without
//                              write permission is refused, not replaced;
//   a symbolic link            followed: its final target is replaced as
//                              above (the link stays a link); a link to
//                              nothing is refused;
//   a character device or FIFO written in place, as a shell's `>` would:
//                              /dev/null discards, /dev/full is a write error;
//                              the device itself is never replaced;
//   a folder, block device     refused.
//   or socket
// Every refusal is ErrorKind::Io naming the path (the CLI's exit code 5).
#pragma once

#include <cstddef>
#include <functional>
#include <string>

#include "core/status.hpp"

namespace canopy::io {

// Reads a whole regular file of at most `max_bytes` bytes
// (ErrorKind::LimitExceeded past it, ErrorKind::Io if it is not a regular
// file or cannot be read). "-" reads standard input to its end, bounded the
// same way (errors name "standard input").
Result<std::string> read_file(const std::string& path, size_t max_bytes);

// read_file for the text formats (OBJ, MTL, scene files, L-systems, view
// files): also refuses a file whose lines end in a lone CR (classic Mac OS),
// naming that, instead of reading it as one long line and blaming whatever
// comes first.
Result<std::string> read_text_file(const std::string& path, size_t max_bytes);

// Writes `bytes` to `path` as the table above says.
Status write_file_atomic(const std::string& path, const std::string& bytes);

// For tests: called after the temporary file is complete and before it is
// renamed over the target (the moment an interrupted run must clean up).
using BeforeRename = std::function<void(const std::string& temporary)>;
Status write_file_atomic(const std::string& path, const std::string& bytes, const BeforeRename& hook);

// Makes SIGINT, SIGTERM and SIGHUP remove the temporary file of a write in
// progress before the process dies of the signal as it would have. A
// program calls it once at start (the CLI does); a host that handles these
// signals itself leaves it uncalled and loses nothing but the clean-up.
void remove_temporaries_on_signals();

} // namespace canopy::io
