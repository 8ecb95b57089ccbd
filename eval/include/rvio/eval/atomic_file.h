// Writing a file so that a reader never sees it half-written: the text goes to a temporary file
// beside it (same folder, so the same file system), which is then renamed over the target (an
// atomic replace on POSIX). A crash leaves at most the temporary file, never a truncated target.
#pragma once

#include <string>

namespace rvio::eval {

/// Writes `text` to `path` through "<path>.tmp.<pid>" and a rename. Throws std::runtime_error
/// naming the path when it cannot be written (the temporary file is removed).
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace rvio::eval
