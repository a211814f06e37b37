// Writing a file so that a kill or a power loss leaves either the old or the new contents, never a mix.
#ifndef SNAKE_DDQN_COMMON_ATOMIC_FILE_H
#define SNAKE_DDQN_COMMON_ATOMIC_FILE_H

#include <string>

namespace snake_ddqn
{
/// Writes `bytes` to `path` atomically: a temporary file ".<name>.tmp-<pid>" in the same directory (created
/// if missing), flushed to disk (fsync), renamed over `path`. Throws std::runtime_error naming the path on
/// failure (the temporary file is removed; an existing `path` is untouched).
void writeFileAtomically(const std::string& path, const std::string& bytes);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_COMMON_ATOMIC_FILE_H
