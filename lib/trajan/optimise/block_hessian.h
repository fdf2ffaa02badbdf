#pragma once

// The Lagrangian Hessian of a transcription whose terms each depend on a few variables: every term contributes a
// dense N x N block over its own columns, and blocks overlap where terms share variables (segment durations, via
// states). This assembles the blocks into Ipopt's lower-triangular triplets, each entry once.

#include <Eigen/Core>
#include <array>
#include <map>
#include <utility>
#include <vector>

namespace trajan::optimise {

template <int N>
class BlockHessian {
 public:
  using Block = Eigen::Matrix<double, N, N>;

  // Adds the next block over `columns` (its slots' variable indices; -1 for a slot that is a constant).
  void add_block(const std::array<int, N>& columns) {
    const int block = num_blocks_++;
    for (int a = 0; a < N; ++a) {
      for (int b = 0; b <= a; ++b) {
        const int ca = columns[static_cast<std::size_t>(a)], cb = columns[static_cast<std::size_t>(b)];
        if (ca < 0 || cb < 0) continue;
        const std::pair<int, int> entry{std::max(ca, cb), std::min(ca, cb)};
        const auto [it, inserted] = index_.emplace(entry, static_cast<int>(structure_.size()));
        if (inserted) structure_.push_back(entry);
        scatter_.push_back({block, a, b, it->second});
      }
    }
  }

  const std::vector<std::pair<int, int>>& structure() const { return structure_; }
  int num_blocks() const { return num_blocks_; }

  // The triplet values of the blocks' sum, blocks in the order they were added.
  Eigen::VectorXd values(const std::vector<Block>& blocks) const {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(structure_.size()));
    for (const Scatter& s : scatter_) v[s.index] += blocks[static_cast<std::size_t>(s.block)](s.a, s.b);
    return v;
  }

 private:
  struct Scatter {
    int block, a, b, index;  // entry (a, b) of `block` goes to structure_[index]
  };
  int num_blocks_ = 0;
  std::map<std::pair<int, int>, int> index_;
  std::vector<std::pair<int, int>> structure_;
  std::vector<Scatter> scatter_;
};

}  // namespace trajan::optimise
