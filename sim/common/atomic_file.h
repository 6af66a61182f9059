#pragma once
// Every output is complete or absent: written to a temporary name beside it, then renamed.
// A leaf utility (standard library only), so any part of sim may write files with it.

#include <filesystem>
#include <string_view>

namespace jointsim::sim {

/// Writes content to path atomically (same-directory temporary + rename). Throws
/// std::runtime_error naming the path on failure, leaving no temporary behind.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view content);

}  // namespace jointsim::sim
