#pragma once

// Per-body scratch of the recursive algorithms, held inline for the usual chain lengths (they run in every
// right-hand side of a simulation, where an allocation per call shows) and on the heap beyond. Internal header.

#include <array>
#include <cstddef>
#include <vector>

namespace trajan::detail {

template <typename T>
class ChainStorage {
 public:
  explicit ChainStorage(int bodies)
      : heap_(bodies > kInline ? static_cast<std::size_t>(bodies) : 0),
        data_(bodies > kInline ? heap_.data() : inline_.data()) {}
  ChainStorage(const ChainStorage&) = delete;  // data_ points into this object
  ChainStorage& operator=(const ChainStorage&) = delete;

  T& operator[](int i) { return data_[i]; }
  const T& operator[](int i) const { return data_[i]; }
  T* data() { return data_; }

 private:
  static constexpr int kInline = 12;
  std::array<T, kInline> inline_;
  std::vector<T> heap_;
  T* data_;
};

}  // namespace trajan::detail
