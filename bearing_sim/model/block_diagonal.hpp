#pragma once
/// Block-diagonal matrix-vector product for the transient residual.
///
/// The CMS ring's reduced stiffness and the bearing's mass matrix are block diagonal (one block per Fourier
/// harmonic and type; 1 x 1 blocks for the balls). A compressed sparse row product spends most of its time on
/// index loads and loop overhead for blocks of ~6 entries; this operator stores the diagonal blocks densely
/// and applies them with fixed-size kernels. The block partition is found from the matrix's exact zeros:
/// the finest partition into contiguous diagonal blocks such that every nonzero lies in a block. The product
/// has an AVX2 + FMA clone chosen at run time (results change at rounding level only).

#include <Eigen/Core>
#include <vector>

namespace bearing {

class BlockDiagonal {
public:
    /// Empty operator (valid() is false).
    BlockDiagonal() = default;
    /// Partition of A (square) into contiguous diagonal blocks; valid() is false when A is not square, or
    /// when a block would be larger than max_block (the matrix is then not usefully block diagonal).
    static BlockDiagonal from_dense(const Eigen::MatrixXd& A, int max_block = 16);

    /// Whether the operator holds a partition (false: use the dense product).
    bool valid() const { return n_ > 0; }
    /// Matrix size.
    int size() const { return n_; }
    /// Number of diagonal blocks.
    int blocks() const { return static_cast<int>(offset_.size()) - 1; }
    /// Size of the largest block.
    int largest_block() const;
    /// y = A x (x and y of size(), not aliased).
    void apply(const double* x, double* y) const;

private:
    /// Consecutive blocks of equal size, applied by one fixed-size loop.
    struct Run {
        int size = 0;  ///< block size
        int count = 0; ///< blocks in the run
        int row = 0;   ///< first row of the run
        int value = 0; ///< index of the run's first value in values_
    };
    int n_ = 0;
    std::vector<int> offset_;    ///< first row of each block, then n_
    std::vector<Run> runs_;      ///< the blocks grouped into runs
    std::vector<double> values_; ///< blocks, column-major, one after the other
};

} // namespace bearing
