#include "bearing_sim/ring/cms.hpp"

#include "common/core/error.hpp"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

namespace bearing {

namespace {

constexpr int max_fourier = 64;
constexpr int max_chebyshev = 16;

void require_int(const char* name, int value, int lo, int hi) {
    if (value < lo || value > hi)
        throw common::Error(std::string("CMS ") + name + " = " + std::to_string(value) +
                            " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

/// T_0..T_nc at x into t; optionally the derivatives dT/dx into dt.
void chebyshev(double x, int nc, double* t, double* dt = nullptr) {
    t[0] = 1.0;
    if (nc >= 1) t[1] = x;
    for (int m = 2; m <= nc; ++m)
        t[m] = 2.0 * x * t[m - 1] - t[m - 2];
    if (dt) {
        dt[0] = 0.0;
        if (nc >= 1) dt[1] = 1.0;
        for (int m = 2; m <= nc; ++m)
            dt[m] = 2.0 * t[m - 1] + 2.0 * x * dt[m - 1] - dt[m - 2];
    }
}

/// Scales a mode to unit largest |component| with that component positive.
void normalise_mode(Eigen::Ref<Eigen::VectorXd> v) {
    Eigen::Index i = 0;
    v.cwiseAbs().maxCoeff(&i);
    v /= v(i);
}

} // namespace

void CmsOptions::validate() const {
    require_int("n_fourier", n_fourier, 1, max_fourier);
    require_int("n_chebyshev", n_chebyshev, 1, max_chebyshev);
    require_int("modes_per_harmonic", modes_per_harmonic, 0, 200);
    common::require_non_negative("CMS f_cut_hz", f_cut_hz, "Hz");
}

CmsRing CmsRing::build(const RingSection& section, const RingMaterial& material, const MeshOptions& mesh,
                       const CmsOptions& options) {
    const RingFe fe(mesh_ring_section(section, mesh), material);
    return CmsRing(fe, section, options);
}

namespace {

/// Throws common::Error unless every raceway node of the mesh lies on the raceway of the section
/// (|z| <= z0, r = raceway_radius(z)).
void check_raceway_nodes(const RingMesh& mesh, const RingSection& section, double z0) {
    for (int node : mesh.raceway_nodes) {
        const Eigen::Vector2d& p = mesh.nodes[node];
        if (std::abs(p.y()) > z0 * (1.0 + 1e-12) ||
            std::abs(p.x() - section.raceway_radius(p.y())) > 1e-9 * z0)
            throw common::Error("CMS: raceway node at (r, z) = (" + common::format_value(p.x()) + ", " +
                                common::format_value(p.y()) + ") m is not on the raceway of the section");
    }
}

/// The raceway interface: u_r and u_z of every raceway node are interface DOFs.
struct RacewayInterface {
    std::vector<int> row; ///< per FE DOF: its row of G, -1 for a non-interface DOF
    /// Interface functions at the interface DOFs: G(row, m) = T_m(zeta) on u_r rows and
    /// G(row, N_c + 1 + m) = T_m(rho) on u_z rows, m = 0..N_c (eqs 17-18).
    Eigen::MatrixXd G;
};

/// The raceway interface of `mesh` (dof_count FE DOFs) for Chebyshev orders 0..nc, zeta = z inv_z0 and
/// rho = (r - r_mid)/r_half.
RacewayInterface raceway_interface(const RingMesh& mesh, int dof_count, int nc, double inv_z0, double r_mid,
                                   double r_half) {
    const int nc1 = nc + 1;
    RacewayInterface iface;
    iface.row.assign(dof_count, -1);
    iface.G = Eigen::MatrixXd::Zero(2 * static_cast<int>(mesh.raceway_nodes.size()), 2 * nc1);
    int row = 0;
    std::vector<double> t(nc1);
    for (int node : mesh.raceway_nodes) {
        const Eigen::Vector2d& p = mesh.nodes[node];
        iface.row[RingFe::dof(node, Component::r)] = row;
        chebyshev(std::clamp(p.y() * inv_z0, -1.0, 1.0), nc, t.data());
        for (int m = 0; m < nc1; ++m)
            iface.G(row, m) = t[m];
        ++row;
        iface.row[RingFe::dof(node, Component::z)] = row;
        chebyshev(std::clamp((p.x() - r_mid) / r_half, -1.0, 1.0), nc, t.data());
        for (int m = 0; m < nc1; ++m)
            iface.G(row, nc1 + m) = t[m];
        ++row;
    }
    return iface;
}

/// The interior DOFs of one harmonic and the partitions of its matrices that the reduction needs.
struct InteriorPartition {
    std::vector<int> index;                    ///< per FE DOF: its interior index, -1 when not interior
    std::vector<int> dofs;                     ///< the interior FE DOFs
    Eigen::SparseMatrix<double> Kii, Mii, Kib; ///< interior stiffness and mass, interior-interface stiffness
};

/// Interior DOFs of harmonic n: all but the interface (interface_row >= 0, n_interface rows); for n = 0 the
/// decoupled torsion U_theta is left out.
InteriorPartition partition_interior(const HarmonicMatrices& fm, const std::vector<int>& interface_row,
                                     int n_interface, int n) {
    const int N = static_cast<int>(interface_row.size());
    InteriorPartition part;
    part.index.assign(N, -1);
    for (int i = 0; i < N; ++i) {
        if (interface_row[i] >= 0) continue;
        if (n == 0 && i % 3 == static_cast<int>(Component::theta)) continue;
        part.index[i] = static_cast<int>(part.dofs.size());
        part.dofs.push_back(i);
    }
    const std::vector<int>& interior_index = part.index;
    const int ni = static_cast<int>(part.dofs.size());
    std::vector<Eigen::Triplet<double>> tkii, tmii, tkib;
    for (int col = 0; col < N; ++col)
        for (Eigen::SparseMatrix<double>::InnerIterator it(fm.stiffness, col); it; ++it) {
            const int ri = interior_index[it.row()];
            if (ri < 0) continue;
            if (interior_index[col] >= 0)
                tkii.emplace_back(ri, interior_index[col], it.value());
            else if (interface_row[col] >= 0)
                tkib.emplace_back(ri, interface_row[col], it.value());
        }
    for (int col = 0; col < N; ++col)
        for (Eigen::SparseMatrix<double>::InnerIterator it(fm.mass, col); it; ++it) {
            const int ri = interior_index[it.row()];
            if (ri >= 0 && interior_index[col] >= 0) tmii.emplace_back(ri, interior_index[col], it.value());
        }
    part.Kii.resize(ni, ni);
    part.Mii.resize(ni, ni);
    part.Kib.resize(ni, n_interface);
    part.Kii.setFromTriplets(tkii.begin(), tkii.end());
    part.Mii.setFromTriplets(tmii.begin(), tmii.end());
    part.Kib.setFromTriplets(tkib.begin(), tkib.end());
    return part;
}

/// Fixed-interface normal modes of the interior (u_r = u_z = 0 on the raceway) into `fixed`: the lowest
/// `keep` and every mode below f_cut_hz (> 0); returns how many are kept.
int fixed_interface_modes(const InteriorPartition& part, int keep, double f_cut_hz, ModeSet& fixed) {
    const int ni = static_cast<int>(part.dofs.size());
    if (keep > 0 || f_cut_hz > 0.0) {
        int k_try = std::min(ni, std::max(keep, f_cut_hz > 0.0 ? keep + 4 : keep));
        for (;;) {
            fixed = lowest_modes(part.Kii, part.Mii, k_try, Eigen::MatrixXd(ni, 0));
            const Eigen::VectorXd f = fixed.frequencies_hz();
            const int below = static_cast<int>((f.array() < f_cut_hz).count());
            if (below < k_try || k_try == ni) {
                keep = std::max(keep, below);
                break;
            }
            k_try = std::min(ni, 2 * k_try);
        }
    }
    return keep;
}

} // namespace

CmsRing::CmsRing(const RingFe& fe, const RingSection& section, const CmsOptions& options)
    : options_(options), section_(section), node_count_(fe.node_count()) {
    options_.validate();
    section_.validate();
    const RingMesh& mesh = fe.mesh();
    if (mesh.raceway_nodes.size() < 3) throw common::Error("CMS: the FE mesh has no raceway");
    z0_ = section_.groove_half_width();
    inv_z0_ = 1.0 / z0_;
    r_mid_ = 0.5 * (section_.shoulder_radius() + section_.groove_bottom_radius());
    r_half_ = 0.5 * section_.groove_depth();
    check_raceway_nodes(mesh, section_, z0_);
    const RacewayInterface iface =
        raceway_interface(mesh, fe.dof_count(), options_.n_chebyshev, inv_z0_, r_mid_, r_half_);
    harmonics_.resize(options_.n_fourier + 1);
    for (int n = 0; n <= options_.n_fourier; ++n)
        harmonics_[n] = reduce_harmonic(fe, iface.row, iface.G, n);
    assemble_blocks();
}

CmsRing::Harmonic CmsRing::reduce_harmonic(const RingFe& fe, const std::vector<int>& interface_row,
                                           const Eigen::MatrixXd& G, int n) const {
    Harmonic h;
    const int N = fe.dof_count();
    const int n_constraint = static_cast<int>(G.cols());
    const HarmonicMatrices fm = fe.matrices(n);
    const InteriorPartition part = partition_interior(fm, interface_row, static_cast<int>(G.rows()), n);
    const int ni = static_cast<int>(part.dofs.size());

    // Constraint modes: interface = G, interior = -Kii^-1 Kib G.
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(part.Kii);
    if (ldlt.info() != Eigen::Success)
        throw common::Error("CMS: fixed-interface stiffness of harmonic " + std::to_string(n) +
                            " is singular");
    const Eigen::MatrixXd Xi = -ldlt.solve(Eigen::MatrixXd(part.Kib * G));

    // Fixed-interface normal modes.
    ModeSet fixed;
    const int keep = fixed_interface_modes(part, options_.modes_per_harmonic, options_.f_cut_hz, fixed);
    h.n_modes = keep;
    h.fixed_hz = keep > 0 ? Eigen::VectorXd(fixed.frequencies_hz().head(keep)) : Eigen::VectorXd(0);
    h.rotation = n == 0 && options_.axial_rotation;

    // Basis: constraint modes, fixed-interface modes, the optional rigid rotation.
    const int b = n_constraint + keep + (h.rotation ? 1 : 0);
    h.psi = Eigen::MatrixXd::Zero(N, b);
    for (int i = 0; i < N; ++i) {
        if (interface_row[i] >= 0)
            h.psi.row(i).head(n_constraint) = G.row(interface_row[i]);
        else if (part.index[i] >= 0)
            h.psi.row(i).head(n_constraint) = Xi.row(part.index[i]);
    }
    for (int k = 0; k < keep; ++k) {
        for (int j = 0; j < ni; ++j)
            h.psi(part.dofs[j], n_constraint + k) = fixed.shapes(j, k);
        normalise_mode(h.psi.col(n_constraint + k));
    }
    if (h.rotation) {
        const double rb = section_.groove_bottom_radius();
        for (int node = 0; node < fe.node_count(); ++node)
            h.psi(RingFe::dof(node, Component::theta), b - 1) = fe.mesh().nodes[node].x() / rb;
    }

    // Reduced stiffness and mass (eqs 15-16), per component for the mode labels.
    const Eigen::MatrixXd Kpsi = fm.stiffness * h.psi;
    h.k = h.psi.transpose() * Kpsi;
    h.k = 0.5 * (h.k + h.k.transpose()).eval();
    for (int c = 0; c < 3; ++c) {
        Eigen::MatrixXd pc = Eigen::MatrixXd::Zero(N, b);
        for (int i = c; i < N; i += 3)
            pc.row(i) = h.psi.row(i);
        h.m_c[c] = pc.transpose() * (fm.mass * pc);
        h.m_c[c] = 0.5 * (h.m_c[c] + h.m_c[c].transpose()).eval();
    }
    h.m = h.m_c[0] + h.m_c[1] + h.m_c[2]; // the consistent mass couples only equal components
    return h;
}

void CmsRing::assemble_blocks() {
    size_ = 0;
    for (int n = 0; n <= options_.n_fourier; ++n)
        for (int t = 0; t < (n == 0 ? 1 : 2); ++t) {
            CmsBlock blk;
            blk.harmonic = n;
            blk.type = static_cast<FourierType>(t);
            blk.offset = size_;
            blk.size = static_cast<int>(harmonics_[n].psi.cols());
            blk.n_modes = harmonics_[n].n_modes;
            blk.axial_rotation = harmonics_[n].rotation;
            blocks_.push_back(blk);
            size_ += blk.size;
        }
    mass_ = Eigen::MatrixXd::Zero(size_, size_);
    stiffness_ = Eigen::MatrixXd::Zero(size_, size_);
    for (const CmsBlock& blk : blocks_) {
        mass_.block(blk.offset, blk.offset, blk.size, blk.size) = harmonics_[blk.harmonic].m;
        stiffness_.block(blk.offset, blk.offset, blk.size, blk.size) = harmonics_[blk.harmonic].k;
    }
}

const CmsBlock& CmsRing::block(int n, FourierType type) const {
    if (n < 0 || n > options_.n_fourier || (n == 0 && type == FourierType::sin))
        throw common::Error("CMS: no block for harmonic n = " + std::to_string(n) +
                            (type == FourierType::sin ? " (sin)" : " (cos)"));
    return blocks_[n == 0 ? 0 : 2 * n - 1 + static_cast<int>(type)];
}

int CmsRing::constraint_index(int n, FourierType type, Component c, int m) const {
    if (c == Component::theta) throw common::Error("CMS: u_theta has no interface coordinates");
    require_int("Chebyshev order m", m, 0, options_.n_chebyshev);
    return block(n, type).offset + (c == Component::z ? options_.n_chebyshev + 1 : 0) + m;
}

int CmsRing::axial_rotation_index() const {
    return options_.axial_rotation ? blocks_[0].offset + blocks_[0].size - 1 : -1;
}

double CmsRing::rho(double z) const {
    return (section_.raceway_radius(z) - r_mid_) / r_half_;
}

void CmsRing::check_z(double z) const {
    if (!(std::abs(z) <= z0_ * (1.0 + 1e-9)))
        throw common::Error("raceway axial position z = " + common::format_value(z) +
                            " m is outside the groove [" + common::format_value(-z0_) + ", " +
                            common::format_value(z0_) + "] m");
}

void CmsRing::evaluate(double theta, double z, double* c, double* s, double* tz, double* tr) const {
    const int nf = options_.n_fourier;
    c[0] = 1.0;
    s[0] = 0.0;
    const double c1 = std::cos(theta), s1 = std::sin(theta);
    for (int n = 1; n <= nf; ++n) {
        c[n] = c[n - 1] * c1 - s[n - 1] * s1;
        s[n] = s[n - 1] * c1 + c[n - 1] * s1;
    }
    chebyshev(std::clamp(z * inv_z0_, -1.0, 1.0), options_.n_chebyshev, tz);
    chebyshev(std::clamp(rho(z), -1.0, 1.0), options_.n_chebyshev, tr);
}

Eigen::Matrix<double, 2, Eigen::Dynamic> CmsRing::raceway_map(double theta, double z) const {
    Eigen::Matrix<double, 2, Eigen::Dynamic> out(2, size_);
    raceway_map(theta, z, out);
    return out;
}

void CmsRing::raceway_map(double theta, double z,
                          Eigen::Ref<Eigen::Matrix<double, 2, Eigen::Dynamic>> out) const {
    check_z(z);
    assert(out.cols() == size_);
    double c[max_fourier + 1], s[max_fourier + 1], tz[max_chebyshev + 1], tr[max_chebyshev + 1];
    evaluate(theta, z, c, s, tz, tr);
    out.setZero();
    const int nc1 = options_.n_chebyshev + 1;
    for (const CmsBlock& blk : blocks_) {
        const double trig = blk.type == FourierType::cos ? c[blk.harmonic] : s[blk.harmonic];
        for (int m = 0; m < nc1; ++m) {
            out(0, blk.offset + m) = trig * tz[m];
            out(1, blk.offset + nc1 + m) = trig * tr[m];
        }
    }
}

void CmsRing::raceway_map_dz(double theta, double z,
                             Eigen::Ref<Eigen::Matrix<double, 2, Eigen::Dynamic>> out) const {
    check_z(z);
    assert(out.cols() == size_);
    double c[max_fourier + 1], s[max_fourier + 1], tz[max_chebyshev + 1], tr[max_chebyshev + 1];
    double dtz[max_chebyshev + 1], dtr[max_chebyshev + 1];
    evaluate(theta, z, c, s, tz, tr);
    chebyshev(std::clamp(z * inv_z0_, -1.0, 1.0), options_.n_chebyshev, tz, dtz);
    chebyshev(std::clamp(rho(z), -1.0, 1.0), options_.n_chebyshev, tr, dtr);
    const double rg = section_.groove_radius;
    const double drho_dz = -z / std::sqrt(std::max(rg * rg - z * z, 1e-300)) / r_half_;
    out.setZero();
    const int nc1 = options_.n_chebyshev + 1;
    for (const CmsBlock& blk : blocks_) {
        const double trig = blk.type == FourierType::cos ? c[blk.harmonic] : s[blk.harmonic];
        for (int m = 0; m < nc1; ++m) {
            out(0, blk.offset + m) = trig * dtz[m] * inv_z0_;
            out(1, blk.offset + nc1 + m) = trig * dtr[m] * drho_dz;
        }
    }
}

Eigen::Vector2d CmsRing::raceway_displacement(const Eigen::Ref<const Eigen::VectorXd>& q, double theta,
                                              double z) const {
    check_z(z);
    assert(q.size() == size_);
    double c[max_fourier + 1], s[max_fourier + 1], tz[max_chebyshev + 1], tr[max_chebyshev + 1];
    evaluate(theta, z, c, s, tz, tr);
    const int nc1 = options_.n_chebyshev + 1;
    double ur = 0.0, uz = 0.0;
    for (const CmsBlock& blk : blocks_) {
        const double trig = blk.type == FourierType::cos ? c[blk.harmonic] : s[blk.harmonic];
        double ar = 0.0, az = 0.0;
        for (int m = 0; m < nc1; ++m) {
            ar += tz[m] * q(blk.offset + m);
            az += tr[m] * q(blk.offset + nc1 + m);
        }
        ur += trig * ar;
        uz += trig * az;
    }
    return {ur, uz};
}

void CmsRing::add_raceway_force(double theta, double z, const Eigen::Vector2d& force,
                                Eigen::Ref<Eigen::VectorXd> Q) const {
    check_z(z);
    assert(Q.size() == size_);
    double c[max_fourier + 1], s[max_fourier + 1], tz[max_chebyshev + 1], tr[max_chebyshev + 1];
    evaluate(theta, z, c, s, tz, tr);
    const int nc1 = options_.n_chebyshev + 1;
    for (const CmsBlock& blk : blocks_) {
        const double trig = blk.type == FourierType::cos ? c[blk.harmonic] : s[blk.harmonic];
        const double fr = trig * force.x(), fz = trig * force.y();
        for (int m = 0; m < nc1; ++m) {
            Q(blk.offset + m) += tz[m] * fr;
            Q(blk.offset + nc1 + m) += tr[m] * fz;
        }
    }
}

Eigen::Matrix<double, Eigen::Dynamic, 6> CmsRing::rigid_body_coordinates() const {
    Eigen::Matrix<double, Eigen::Dynamic, 6> R = Eigen::Matrix<double, Eigen::Dynamic, 6>::Zero(size_, 6);
    using C = Component;
    using T = FourierType;
    R(constraint_index(1, T::cos, C::r, 0), 0) = 1.0; // x: u_r = cos, u_theta = -sin
    R(constraint_index(1, T::sin, C::r, 0), 1) = 1.0; // y: u_r = sin, u_theta = cos
    R(constraint_index(0, T::cos, C::z, 0), 2) = 1.0; // z
    // rotation about x: u_r = -z sin, u_theta = -z cos, u_z = r sin
    R(constraint_index(1, T::sin, C::r, 1), 3) = -z0_;
    R(constraint_index(1, T::sin, C::z, 0), 3) = r_mid_;
    R(constraint_index(1, T::sin, C::z, 1), 3) = r_half_;
    // rotation about y: u_r = z cos, u_theta = -z sin, u_z = -r cos
    R(constraint_index(1, T::cos, C::r, 1), 4) = z0_;
    R(constraint_index(1, T::cos, C::z, 0), 4) = -r_mid_;
    R(constraint_index(1, T::cos, C::z, 1), 4) = -r_half_;
    if (options_.axial_rotation) R(axial_rotation_index(), 5) = section_.groove_bottom_radius();
    return R;
}

Eigen::Vector3d CmsRing::node_displacement(const Eigen::Ref<const Eigen::VectorXd>& q, int node,
                                           double theta) const {
    if (node < 0 || node >= node_count_)
        throw common::Error("CMS: node = " + std::to_string(node) + " is out of range [0, " +
                            std::to_string(node_count_ - 1) + "]");
    Eigen::Vector3d u = Eigen::Vector3d::Zero();
    for (const CmsBlock& blk : blocks_) {
        const Eigen::MatrixXd& psi = harmonics_[blk.harmonic].psi;
        Eigen::Vector3d U;
        for (int c = 0; c < 3; ++c)
            U(c) = psi.row(3 * node + c).dot(q.segment(blk.offset, blk.size));
        const double a = blk.harmonic * theta;
        if (blk.harmonic == 0) {
            u += U;
        } else if (blk.type == FourierType::cos) {
            u += Eigen::Vector3d(U(0) * std::cos(a), U(1) * std::sin(a), U(2) * std::cos(a));
        } else {
            u += Eigen::Vector3d(U(0) * std::sin(a), -U(1) * std::cos(a), U(2) * std::sin(a));
        }
    }
    return u;
}

std::vector<HarmonicEnergy> CmsRing::harmonic_energy(const Eigen::Ref<const Eigen::VectorXd>& q) const {
    assert(q.size() == size_);
    std::vector<HarmonicEnergy> out(options_.n_fourier + 1);
    for (int n = 0; n <= options_.n_fourier; ++n)
        out[n].harmonic = n;
    for (const CmsBlock& blk : blocks_) {
        const Harmonic& h = harmonics_[blk.harmonic];
        const auto qb = q.segment(blk.offset, blk.size);
        HarmonicEnergy& e = out[blk.harmonic];
        for (int c = 0; c < 3; ++c)
            e.mass_norm(c) += qb.dot(h.m_c[c] * qb);
        e.strain_energy += 0.5 * qb.dot(h.k * qb);
    }
    return out;
}

} // namespace bearing
