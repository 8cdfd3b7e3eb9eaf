// A grade run's files: folders, whole reads, the temporaries a killed writer left, stable hashes.
// Every file is written by report/atomic_write.h (a temporary in its folder, synced, renamed over
// the final name, the folder synced), so a reader sees the old file or the new one, never half.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "common/expected.h"

namespace fiatlux::grade {

// Creates `path` and its parents; an existing folder is fine.
Status make_dirs(const std::string& path);

// The whole file, or nullopt when it cannot be read. At most `max_bytes` are read.
std::optional<std::string> read_whole(const std::string& path, size_t max_bytes = 64u << 20);

// Removes the temporary files a killed writer left in `dir` (names starting with report::kTemporaryPrefix).
void remove_stale_temporaries(const std::string& dir);

// Removes a folder and everything under it; errors are ignored.
void remove_tree(const std::string& path);

// FNV-1a, 64 bits: stable across machines and runs (std::hash is not).
uint64_t fnv1a64(const std::string& data, uint64_t seed = 14695981039346656037ull);
std::string hex64(uint64_t v);

}  // namespace fiatlux::grade
