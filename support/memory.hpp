// support/memory.hpp — the memory fcv may use for the large arrays of a run (verdict bit vectors of every
// quadruple): `--max-memory SIZE` on the CLI (docs/cli.md §Commands), the machine's physical memory by
// default. A run that would need more stops before it starts, with a message that says how much it needs.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

namespace fcv {

void set_memory_limit(std::uint64_t bytes);  // 0: back to the default
std::uint64_t memory_limit();
// "4G", "512M", "1.5T", "100000" (bytes); binary units K, M, G, T (2^10 …), an optional trailing "B" or "iB".
// nullopt when the text is not a size.
std::optional<std::uint64_t> parse_size(const std::string& text);
std::string size_text(std::uint64_t bytes);  // "3.8 GiB", "512 MiB", "900 B"

}  // namespace fcv
