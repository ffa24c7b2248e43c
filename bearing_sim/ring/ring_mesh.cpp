#include "bearing_sim/ring/ring_mesh.hpp"

#include "common/core/error.hpp"

#include <cassert>
#include <cmath>
#include <string>

namespace bearing {

namespace {

void require_count(const char* name, int value, int lo, int hi) {
    if (value < lo || value > hi)
        throw common::Error(std::string("ring mesh ") + name + " = " + std::to_string(value) +
                            " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

/// Column data of the mapped mesh: axial position and bore radius of every node column.
struct Columns {
    std::vector<double> z;
    std::vector<double> r_in;
    std::vector<char> on_raceway;
};

/// Appends the 2 n nodes (element end and mid points, the start excluded) of n graded elements from a to b;
/// element lengths grow geometrically by `ratio` overall (last / first).
void append_graded(std::vector<double>& out, double a, double b, int n, double ratio) {
    const double q = n > 1 ? std::pow(ratio, 1.0 / (n - 1)) : 1.0;
    double total = 0.0;
    for (int i = 0; i < n; ++i)
        total += std::pow(q, i);
    double x = a;
    for (int i = 0; i < n; ++i) {
        const double h = (b - a) * std::pow(q, i) / total;
        out.push_back(x + 0.5 * h);
        out.push_back(i + 1 == n ? b : x + h);
        x += h;
    }
}

RingMesh build_grid(const Columns& c, double r_outer, int n_r) {
    RingMesh m;
    m.columns = static_cast<int>(c.z.size());
    m.rows = 2 * n_r + 1;
    assert(m.columns % 2 == 1);
    m.nodes.reserve(static_cast<std::size_t>(m.columns) * m.rows);
    for (int k = 0; k < m.columns; ++k)
        for (int j = 0; j < m.rows; ++j) {
            const double t = static_cast<double>(j) / (m.rows - 1);
            m.nodes.emplace_back(c.r_in[k] + t * (r_outer - c.r_in[k]), c.z[k]);
        }
    const int n_z = (m.columns - 1) / 2;
    for (int e = 0; e < n_z; ++e)
        for (int f = 0; f < n_r; ++f) {
            std::array<int, 9> el{};
            for (int b = 0; b < 3; ++b)
                for (int a = 0; a < 3; ++a)
                    el[a + 3 * b] = m.grid_node(2 * e + a, 2 * f + b);
            m.elements.push_back(el);
        }
    for (int k = 0; k < m.columns; ++k) {
        m.outer_nodes.push_back(m.grid_node(k, m.rows - 1));
        if (c.on_raceway[k]) m.raceway_nodes.push_back(m.grid_node(k, 0));
    }
    for (int e = 0; e < n_z; ++e)
        if (c.on_raceway[2 * e] && c.on_raceway[2 * e + 1] && c.on_raceway[2 * e + 2])
            m.raceway_edges.push_back(
                {m.grid_node(2 * e, 0), m.grid_node(2 * e + 1, 0), m.grid_node(2 * e + 2, 0)});
    return m;
}

} // namespace

void MeshOptions::validate() const {
    require_count("radial_elements", radial_elements, 1, 200);
    require_count("groove_elements", groove_elements, 1, 400);
    require_count("land_elements", land_elements, 1, 400);
    common::require_range("ring mesh land_grading", land_grading, 0.05, 20.0);
}

RingMesh mesh_ring_section(const RingSection& s, const MeshOptions& opt) {
    s.validate();
    opt.validate();
    const double z0 = s.groove_half_width();
    const double psi0 = s.groove_half_angle();
    const double half_w = 0.5 * s.width;
    const double rs = s.shoulder_radius();

    // Left shoulder from the side face z = -W/2 to the groove edge; element lengths shrink towards the
    // groove.
    std::vector<double> left{-half_w};
    append_graded(left, -half_w, -z0, opt.land_elements, 1.0 / opt.land_grading);
    Columns c;
    for (double z : left) {
        c.z.push_back(z);
        c.r_in.push_back(rs);
        c.on_raceway.push_back(0);
    }
    c.z.back() = -z0;
    c.on_raceway.back() = 1; // the groove edge belongs to the raceway arc
    // Groove: equal angle steps on the arc, psi from -psi0 to psi0 (2 nodes per element).
    const int ng = opt.groove_elements;
    for (int i = 1; i <= 2 * ng; ++i) {
        const double psi = -psi0 + psi0 * i / ng;
        const double z = i == 2 * ng ? z0 : s.groove_radius * std::sin(psi);
        c.z.push_back(z);
        c.r_in.push_back(i == 2 * ng ? rs : s.groove_centre_radius() + s.groove_radius * std::cos(psi));
        c.on_raceway.push_back(1);
    }
    // Right shoulder, mirror of the left one.
    std::vector<double> right;
    append_graded(right, z0, half_w, opt.land_elements, opt.land_grading);
    for (double z : right) {
        c.z.push_back(z);
        c.r_in.push_back(rs);
        c.on_raceway.push_back(0);
    }
    return build_grid(c, s.outer_radius(), opt.radial_elements);
}

RingMesh mesh_rectangular_section(double r_inner, double r_outer, double z_min, double z_max, int n_r,
                                  int n_z) {
    common::require_positive("rectangular section r_inner", r_inner, "m");
    common::require_finite("rectangular section z_min", z_min, "m");
    if (!(r_outer > r_inner))
        throw common::Error("rectangular section r_outer = " + common::format_value(r_outer) +
                            " m must be > r_inner = " + common::format_value(r_inner) + " m");
    if (!(z_max > z_min))
        throw common::Error("rectangular section z_max = " + common::format_value(z_max) +
                            " m must be > z_min = " + common::format_value(z_min) + " m");
    require_count("radial_elements", n_r, 1, 400);
    require_count("axial elements", n_z, 1, 400);
    Columns c;
    for (int k = 0; k <= 2 * n_z; ++k) {
        c.z.push_back(z_min + (z_max - z_min) * k / (2.0 * n_z));
        c.r_in.push_back(r_inner);
        c.on_raceway.push_back(0);
    }
    return build_grid(c, r_outer, n_r);
}

} // namespace bearing
