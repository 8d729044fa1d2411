#include "seahold/core/random.hpp"

namespace seahold {

Rng Rng::stream(std::uint64_t seed, std::string_view purpose) {
  std::uint64_t h = 1469598103934665603ull ^ seed;
  for (char c : purpose) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  // splitmix64 finaliser
  h += 0x9e3779b97f4a7c15ull;
  h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ull;
  h = (h ^ (h >> 27)) * 0x94d049bb133111ebull;
  return Rng(h ^ (h >> 31));
}

}  // namespace seahold
