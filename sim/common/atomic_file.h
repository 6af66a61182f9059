#pragma once
// Every output is complete or absent: written to a temporary name beside it, then renamed.
// A leaf utility (standard library only), so any part of sim may write files with it.

#include <filesystem>
#include <functional>
#include <ostream>
#include <string_view>

namespace jointsim::sim {

/// Writes content to path atomically (same-directory temporary + rename). Throws
/// std::runtime_error naming the path on failure, leaving no temporary behind.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view content);
/// The same for content too large to build in memory: write streams it into the temporary.
void WriteFileAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& write);

}  // namespace jointsim::sim
