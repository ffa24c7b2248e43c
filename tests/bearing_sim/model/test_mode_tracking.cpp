#include "bearing_sim/analysis/bearing_analysis.hpp"
#include "bearing_sim/config/bearing_config.hpp"
#include "bearing_sim/io/results_io.hpp"
#include "bearing_sim/model/mode_tracking.hpp"
#include "common/core/error.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

using namespace bearing;

namespace {

/// A diagonal, non-uniform mass matrix [kg].
Eigen::MatrixXd test_mass(int n) {
    Eigen::VectorXd d(n);
    for (int i = 0; i < n; ++i)
        d(i) = 1.0 + 0.5 * i;
    return d.asDiagonal();
}

/// Modes of K x = lambda M x, ascending (columns M-normalised).
Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> modes_of(const Eigen::MatrixXd& k,
                                                                   const Eigen::MatrixXd& m) {
    return Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd>(k, m);
}

} // namespace

TEST(ModeTracking, MacIsMassWeightedAndScaleInvariant) {
    const Eigen::MatrixXd m = test_mass(3);
    Eigen::MatrixXd a(3, 2), b(3, 2);
    a << 1, 0, 0, 1, 0, 0;
    b << -2, 1, 0, 1, 0, 0; // b0 = -2 a0; b1 = a0 + a1
    const Eigen::MatrixXd mac = mac_matrix(a, b, m);
    EXPECT_NEAR(mac(0, 0), 1.0, 1e-15);
    EXPECT_NEAR(mac(1, 0), 0.0, 1e-15);
    // a0^T M b1 = 1, a0^T M a0 = 1, b1^T M b1 = 1 + 1.5: MAC = 1/2.5; a1: 1.5^2 / (1.5 * 2.5).
    EXPECT_NEAR(mac(0, 1), 1.0 / 2.5, 1e-15);
    EXPECT_NEAR(mac(1, 1), 1.5 / 2.5, 1e-15);
    EXPECT_THROW(mac_matrix(a, Eigen::MatrixXd::Zero(3, 1), m), common::Error);
    EXPECT_THROW(mac_matrix(a, Eigen::MatrixXd::Ones(2, 1), m), common::Error);
}

TEST(ModeTracking, AssignmentMaximisesTheTotalScore) {
    // Greedy on the largest entry takes (0,0) = 0.9 and is left with 0.1 + 0.1; the optimum is 0.8 + 0.8.
    Eigen::MatrixXd s(2, 2);
    s << 0.9, 0.8, 0.8, 0.1;
    EXPECT_EQ(assign_max_score(s), (std::vector<int>{1, 0}));
    // Rectangular both ways.
    Eigen::MatrixXd r(2, 4);
    r << 0.1, 0.2, 0.95, 0.3, 0.05, 0.9, 0.92, 0.0;
    EXPECT_EQ(assign_max_score(r), (std::vector<int>{2, 1}));
    EXPECT_EQ(assign_max_score(r.transpose()), (std::vector<int>{-1, 1, 0, -1}));
}

TEST(ModeTracking, DegenerateGroupsByRelativeFrequency) {
    const auto g = degenerate_groups({100.0, 50.0, 100.0 + 1e-5, 50.0, 200.0}, 1e-6);
    ASSERT_EQ(g.size(), 3u);
    EXPECT_EQ(g[0], (std::vector<int>{1, 3}));
    EXPECT_EQ(g[1], (std::vector<int>{0, 2}));
    EXPECT_EQ(g[2], (std::vector<int>{4}));
}

TEST(ModeTracking, FollowsTwoModesWhoseFrequencyOrderSwaps) {
    // Two uncoupled families cross: at point 1 the "A" shape is below the "B" shape, at point 2 above.
    // Rank matching would swap them; the tracker follows the shapes.
    const int n = 4;
    const Eigen::MatrixXd m = test_mass(n);
    Eigen::MatrixXd shape_a = Eigen::MatrixXd::Zero(n, 1), shape_b = Eigen::MatrixXd::Zero(n, 1);
    shape_a << 1.0, 0.3, 0.0, 0.0;
    shape_b << 0.0, 0.0, 1.0, -0.4;
    auto stiffness = [&](double fa, double fb) {
        // K = M Phi diag(w^2) Phi^T M on the two shapes (+ a stiff remainder) so that A and B are modes.
        Eigen::MatrixXd phi(n, n);
        phi << shape_a, shape_b, Eigen::MatrixXd::Zero(n, 2);
        phi(1, 2) = 1.0;
        phi(3, 3) = 1.0;
        // M-orthonormalise (A and B are M-orthogonal already; the remainder is made so).
        for (int j = 0; j < n; ++j) {
            for (int i = 0; i < j; ++i)
                phi.col(j) -= phi.col(i).dot(m * phi.col(j)) * phi.col(i);
            phi.col(j) /= std::sqrt(phi.col(j).dot(m * phi.col(j)));
        }
        Eigen::VectorXd w2(n);
        w2 << fa * fa, fb * fb, 1e6, 2e6;
        return Eigen::MatrixXd(m * phi * w2.asDiagonal() * phi.transpose() * m);
    };
    const auto s1 = modes_of(stiffness(10.0, 12.0), m);
    const auto s2 = modes_of(stiffness(13.0, 11.0), m);
    const auto f = [](const Eigen::VectorXd& lam) {
        std::vector<double> out;
        for (Eigen::Index i = 0; i < lam.size(); ++i)
            out.push_back(std::sqrt(lam(i)));
        return out;
    };
    // Point 1, ascending: 0 = A (10), 1 = B (12); point 2: 0 = B (11), 1 = A (13).
    const TrackStep t = track_modes(s1.eigenvectors(), s2.eigenvectors(), f(s2.eigenvalues()), m);
    ASSERT_EQ(t.index.size(), 4u);
    EXPECT_EQ(t.index[0], 1);
    EXPECT_EQ(t.index[1], 0);
    EXPECT_EQ(t.index[2], 2);
    EXPECT_EQ(t.index[3], 3);
    for (double mac : t.mac)
        EXPECT_NEAR(mac, 1.0, 1e-10);
    EXPECT_NEAR(f(s2.eigenvalues())[t.index[0]], 13.0, 1e-9); // family A continues at 13
}

TEST(ModeTracking, DegeneratePairKeepsMacOneUnderAnArbitraryBasis) {
    // A pair of equal frequencies: the solver's basis may come out rotated by any angle; the tracker scores
    // the pair as a subspace and rotates it back onto the tracked shapes.
    const int n = 3;
    const Eigen::MatrixXd m = Eigen::MatrixXd::Identity(n, n);
    const Eigen::MatrixXd tracked = Eigen::MatrixXd::Identity(n, n);
    const double c = std::cos(0.7), s = std::sin(0.7);
    Eigen::MatrixXd next(n, n);
    next << 0, c, -s, 0, s, c, 1, 0, 0; // column 0: the single mode e2; columns 1-2: the pair, rotated
    const TrackStep t = track_modes(tracked, next, {5.0, 20.0, 20.0}, m);
    EXPECT_EQ(t.index[2], 0);
    EXPECT_TRUE((t.index[0] == 1 && t.index[1] == 2) || (t.index[0] == 2 && t.index[1] == 1));
    for (double mac : t.mac)
        EXPECT_NEAR(mac, 1.0, 1e-12);
    EXPECT_LT((t.shapes - tracked).norm(), 1e-12);
    // Without the degenerate grouping the rotated pair is only partly correlated with each tracked mode.
    const Eigen::MatrixXd mac = mac_matrix(tracked, next, m);
    EXPECT_NEAR(mac(0, 1), c * c, 1e-12);
}

TEST(BearingModel, AxialModeTrackedThroughVeeringAt18umClearance) {
    // With 18 um clearance the ring's axial mode (3.85 kHz dry, 0 rpm) and the n = 0 ball mode (3.06 kHz)
    // share their kinetic energy about 50/50 near 4000 rpm: the automatic label "axial" passes from the
    // upper to the lower mode, and matching by label and rank jumped from ~3.8 to ~3.0 kHz (ratio 0.80).
    // Tracked by shape, the axial family stays on its (upper) branch and its ratio moves smoothly.
    const BearingConfig c = load_bearing_config(
        std::string(EHLB_SOURCE_DIR) + "/configs/6202.toml",
        {"geometry.radial_clearance=18e-6", "sweep.speed_min=0", "sweep.speed_max=6000", "sweep.points=5"});
    const SweepResult sw = run_speed_sweep(c, build_outer_ring(c));
    ASSERT_EQ(sw.points.size(), 5u);
    std::size_t axial = sw.keys.size();
    for (std::size_t k = 0; k < sw.keys.size(); ++k)
        if (sw.keys[k] == "axial 1") axial = k;
    ASSERT_LT(axial, sw.keys.size());
    double previous = 1.0;
    for (const SweepPoint& p : sw.points) {
        ASSERT_GT(p.f_lubricated[axial], 0.0) << p.speed_rpm;
        ASSERT_GT(p.f_dry[axial], 0.0) << p.speed_rpm;
        const double ratio = p.f_lubricated[axial] / p.f_dry[axial];
        EXPECT_NEAR(ratio, previous, 0.03) << p.speed_rpm << " rpm";
        EXPECT_GT(p.f_lubricated[axial], 3500.0) << p.speed_rpm << " rpm";
        EXPECT_GE(p.mac_lubricated[axial], uncertain_track_mac) << p.speed_rpm << " rpm";
        EXPECT_GE(p.mac_dry[axial], uncertain_track_mac) << p.speed_rpm << " rpm";
        previous = ratio;
    }
    EXPECT_TRUE(uncertain_tracks(sw).empty()) << uncertain_tracks(sw).front();
}

TEST(ModeTracking, UncertainTracksAreReported) {
    SweepResult sw;
    sw.keys = {"axial 1", "tilting 1"};
    SweepPoint p;
    p.speed_rpm = 0;
    p.mac_lubricated = p.mac_dry = p.mac_lub_dry = {1.0, 1.0};
    sw.points.push_back(p);
    p.speed_rpm = 500;
    p.mac_lubricated = {0.5, 0.99};
    p.mac_lub_dry = {0.9, 0.7};
    sw.points.push_back(p);
    const std::vector<std::string> w = uncertain_tracks(sw);
    ASSERT_EQ(w.size(), 2u);
    EXPECT_NE(w[0].find("'axial 1' (lubricated) tracked from 0 rpm to 500 rpm with MAC 0.5"),
              std::string::npos)
        << w[0];
    EXPECT_NE(w[1].find("'tilting 1' at 500 rpm: lubricated and dry shapes differ"), std::string::npos)
        << w[1];
    EXPECT_TRUE(uncertain_tracks(sw, 0.4).empty());
}

TEST(ModeTracking, SweepCsvPutsTheMacColumnsLast) {
    // sweep.csv: the fixed columns, then per tracked mode f_<mode>_hz, f_dry_<mode>_hz, ratio_<mode> (the
    // layout before the MACs were added, so readers by column position keep working), then every
    // mac_<mode> (the smallest of the three MACs) at the end of the row.
    const BearingConfig c =
        load_bearing_config(std::string(EHLB_SOURCE_DIR) + "/configs/6202.toml", {"contact.model=ehl-fit"});
    SweepResult sw;
    sw.keys = {"tilting 1", "flexural in-plane 1"};
    for (int i = 0; i < 2; ++i) {
        SweepPoint p;
        p.speed_rpm = 1000.0 * i;
        p.f_lubricated = {900.0 + i, 12000.0 + i};
        p.f_dry = {800.0, 12500.0};
        p.mac_lubricated = {0.91, 0.97};
        p.mac_dry = {0.93, 0.95};
        p.mac_lub_dry = {0.92, 0.99};
        p.label_lubricated = p.label_dry = {"tilting", "flexural in-plane"};
        sw.points.push_back(p);
    }
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("ehlb_sweep_csv_columns_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    write_sweep(dir, c, sw);
    std::ifstream in(dir / "sweep.csv");
    std::string line;
    std::vector<std::vector<std::string>> rows;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::vector<std::string> cells;
        std::stringstream ss(line);
        for (std::string cell; std::getline(ss, cell, ',');)
            cells.push_back(cell);
        rows.push_back(cells);
    }
    std::filesystem::remove_all(dir);
    ASSERT_EQ(rows.size(), 3u);
    const std::vector<std::string> fixed{"speed_rpm",
                                         "alpha_inner_deg",
                                         "alpha_outer_deg",
                                         "alpha_inner_nocf_deg",
                                         "alpha_outer_nocf_deg",
                                         "alpha_dry_deg",
                                         "Q_inner_N",
                                         "Q_outer_N",
                                         "Q_inner_nocf_N",
                                         "Q_outer_nocf_N",
                                         "Q_dry_N",
                                         "axial_stiffness_N_per_m"};
    std::vector<std::string> expected = fixed;
    for (const std::string m : {"tilting_1", "flexural_in_plane_1"})
        for (const std::string& col : {"f_" + m + "_hz", "f_dry_" + m + "_hz", "ratio_" + m})
            expected.push_back(col);
    expected.push_back("mac_tilting_1");
    expected.push_back("mac_flexural_in_plane_1");
    EXPECT_EQ(rows[0], expected);
    // Every MAC column after every frequency and ratio column.
    std::size_t first_mac = rows[0].size(), last_other = 0;
    for (std::size_t i = 0; i < rows[0].size(); ++i) {
        if (rows[0][i].rfind("mac_", 0) == 0)
            first_mac = std::min(first_mac, i);
        else
            last_other = i;
    }
    EXPECT_GT(first_mac, last_other);
    EXPECT_EQ(rows[0].size() - first_mac, sw.keys.size());
    ASSERT_EQ(rows[2].size(), expected.size());
    EXPECT_NEAR(std::stod(rows[2][12]), 901.0, 1e-9);                 // f_tilting_1_hz
    EXPECT_NEAR(std::stod(rows[2][14]), 901.0 / 800.0, 1e-9);         // ratio_tilting_1
    EXPECT_NEAR(std::stod(rows[2][rows[2].size() - 2]), 0.91, 1e-12); // mac_tilting_1
    EXPECT_NEAR(std::stod(rows[2][rows[2].size() - 1]), 0.95, 1e-12); // mac_flexural_in_plane_1
}
