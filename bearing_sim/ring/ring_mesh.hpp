#pragma once
/// Structured (mapped) mesh of 9-node quadrilaterals (Q9) over an axisymmetric ring cross-section.
///
/// The mesh lives in the (r, z) half-plane [m]. It is a tensor grid of (2 n_z + 1) x (2 n_r + 1) nodes:
/// columns k = 0 .. 2 n_z at increasing z, rows j = 0 .. 2 n_r from the bore (row 0, carrying the
/// raceway) to the outer diameter. Node index = k (2 n_r + 1) + j (radial index fastest, which keeps the
/// matrix bandwidth small). Element nodes are in tensor order: local node a + 3 b, with a = 0, 1, 2 along
/// the element coordinate xi (axial, increasing z) and b = 0, 1, 2 along eta (radial, increasing r).
///
/// Ring section (mesh_ring_section): three axial blocks, left shoulder / groove / right shoulder. Groove
/// columns are placed at equal angles of the raceway arc seen from its centre of curvature, so every
/// raceway node, mid-side nodes included, lies exactly on the arc; the raceway is a mesh boundary.
/// Radial lines are straight (constant z) and nodes are evenly spaced along them.

#include "bearing_sim/ring/ring_section.hpp"

#include <Eigen/Core>
#include <array>
#include <vector>

namespace bearing {

/// Refinement parameters of the mapped ring-section mesh.
struct MeshOptions {
    int radial_elements = 4; ///< elements through the wall (bore to OD) [-], >= 1
    int groove_elements = 8; ///< elements across the raceway arc [-], >= 1
    int land_elements = 5;   ///< elements along each shoulder (groove edge to side face) [-], >= 1
    double land_grading =
        1.5; ///< ratio of the element length at the side face to that at the groove edge [-], > 0

    /// Throws common::Error naming the option and value when an option is out of range.
    void validate() const;
};

/// A Q9 mesh of an axisymmetric cross-section.
struct RingMesh {
    std::vector<Eigen::Vector2d> nodes;       ///< node coordinates (r, z) [m]
    std::vector<std::array<int, 9>> elements; ///< Q9 connectivity, tensor order (see file comment)
    std::vector<int> raceway_nodes; ///< nodes on the raceway arc, increasing z, mid-side nodes included
    std::vector<std::array<int, 3>>
        raceway_edges;            ///< element edges on the arc: (start, mid, end) nodes, increasing z
    std::vector<int> outer_nodes; ///< nodes on the outer cylinder r = R_o, increasing z
    int columns = 0;              ///< node columns 2 n_z + 1 (axial direction)
    int rows = 0;                 ///< node rows 2 n_r + 1 (radial direction)

    int node_count() const { return static_cast<int>(nodes.size()); }
    /// Node index at grid column k (axial) and row j (radial).
    int grid_node(int k, int j) const { return k * rows + j; }
};

/// Meshes the outer-ring section (validated first). Throws common::Error on invalid options or geometry.
RingMesh mesh_ring_section(const RingSection& section, const MeshOptions& options = {});

/// Meshes a rectangular section r_inner <= r <= r_outer, z_min <= z <= z_max [m] with n_r x n_z uniform Q9
/// elements (used for slender test rings; the mesh has no raceway).
RingMesh mesh_rectangular_section(double r_inner, double r_outer, double z_min, double z_max, int n_r,
                                  int n_z);

} // namespace bearing
