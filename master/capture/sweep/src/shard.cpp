#include "dualcap/sweep/shard.hpp"

#include <charconv>

namespace dualcap::sweep {
namespace {

bool parse_count(std::string_view text, std::size_t& value) {
  const auto [ptr, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return !text.empty() && error == std::errc() && ptr == text.data() + text.size();
}

}  // namespace

std::size_t Shard::size_of(std::size_t total) const noexcept {
  return total / count + (total % count > index - 1 ? 1 : 0);
}

std::string Shard::text() const { return std::to_string(index) + "/" + std::to_string(count); }

std::optional<Shard> parse_shard(std::string_view text) {
  const auto slash = text.find('/');
  Shard shard;
  if (slash == std::string_view::npos || !parse_count(text.substr(0, slash), shard.index) ||
      !parse_count(text.substr(slash + 1), shard.count) || shard.count == 0 || shard.index == 0 ||
      shard.index > shard.count) {
    return std::nullopt;
  }
  return shard;
}

}  // namespace dualcap::sweep
