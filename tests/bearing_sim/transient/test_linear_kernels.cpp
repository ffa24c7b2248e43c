// Kernels of the transient residual and correction: BlockDiagonal (partition and product) and
// dense_matvec, against Eigen's dense products.
#include "bearing_sim/model/block_diagonal.hpp"
#include "bearing_sim/transient/dense_matvec.hpp"

#include <Eigen/Core>
#include <gtest/gtest.h>
#include <random>
#include <vector>

using namespace bearing;

namespace {

/// Block-diagonal matrix with the given block sizes and random entries (no exact zeros inside a block).
Eigen::MatrixXd block_matrix(const std::vector<int>& sizes, std::mt19937& rng) {
    int n = 0;
    for (int s : sizes)
        n += s;
    std::uniform_real_distribution<double> u(0.5, 1.5);
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
    int o = 0;
    for (int s : sizes) {
        for (int i = 0; i < s; ++i)
            for (int j = 0; j < s; ++j)
                A(o + i, o + j) = (i + j) % 2 ? -u(rng) : u(rng);
        o += s;
    }
    return A;
}

} // namespace

TEST(BlockDiagonal, FindsTheBlocksAndMatchesTheDenseProduct) {
    std::mt19937 rng(7);
    // the CMS ring (17 x 6) followed by 16 ball DOFs, and a mix of sizes with a generic (7) block
    for (const std::vector<int>& sizes : {std::vector<int>(17, 6), std::vector<int>{6, 6, 6, 1, 1, 1, 1},
                                          std::vector<int>{2, 7, 1, 4, 4, 8, 3}}) {
        const Eigen::MatrixXd A = block_matrix(sizes, rng);
        const BlockDiagonal b = BlockDiagonal::from_dense(A);
        ASSERT_TRUE(b.valid());
        EXPECT_EQ(b.blocks(), static_cast<int>(sizes.size()));
        int largest = 0;
        for (int s : sizes)
            largest = std::max(largest, s);
        EXPECT_EQ(b.largest_block(), largest);
        const Eigen::VectorXd x = Eigen::VectorXd::Random(A.rows());
        Eigen::VectorXd y(A.rows());
        b.apply(x.data(), y.data());
        const Eigen::VectorXd ref = A * x;
        EXPECT_LE((y - ref).lpNorm<Eigen::Infinity>(), 1e-14 * ref.lpNorm<Eigen::Infinity>());
    }
}

TEST(BlockDiagonal, CouplingMergesBlocksAndLargeBlocksAreRefused) {
    std::mt19937 rng(3);
    Eigen::MatrixXd A = block_matrix({2, 2, 2}, rng);
    // one entry coupling the first and the last block (below the diagonal only) merges all three
    A(5, 0) = 0.25;
    const BlockDiagonal merged = BlockDiagonal::from_dense(A);
    ASSERT_TRUE(merged.valid());
    EXPECT_EQ(merged.blocks(), 1);
    const Eigen::VectorXd x = Eigen::VectorXd::Random(6);
    Eigen::VectorXd y(6);
    merged.apply(x.data(), y.data());
    EXPECT_LE((y - A * x).lpNorm<Eigen::Infinity>(), 1e-14);
    // a block larger than max_block: not usefully block diagonal
    EXPECT_FALSE(BlockDiagonal::from_dense(A, 5).valid());
    EXPECT_FALSE(BlockDiagonal::from_dense(Eigen::MatrixXd::Ones(3, 4)).valid());
    // a zero row and column is its own 1 x 1 block
    Eigen::MatrixXd Z = block_matrix({3, 1, 3}, rng);
    Z(3, 3) = 0.0;
    const BlockDiagonal z = BlockDiagonal::from_dense(Z);
    ASSERT_TRUE(z.valid());
    EXPECT_EQ(z.blocks(), 3);
}

TEST(DenseMatvec, MatchesEigenForEverySizeClass) {
    for (int n : {1, 2, 3, 4, 5, 7, 8, 63, 118, 130}) {
        const Eigen::MatrixXd A = Eigen::MatrixXd::Random(n, n);
        const Eigen::VectorXd x = Eigen::VectorXd::Random(n);
        Eigen::VectorXd y = Eigen::VectorXd::Constant(n, 1e300); // overwritten, not accumulated into
        dense_matvec(n, A.data(), x.data(), y.data());
        const Eigen::VectorXd ref = A * x;
        EXPECT_LE((y - ref).lpNorm<Eigen::Infinity>(), 1e-13 * (1.0 + ref.lpNorm<Eigen::Infinity>())) << n;
    }
}
