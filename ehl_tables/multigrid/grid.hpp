#pragma once
/// Uniform vertex-centred grids of the EHL solver in the paper's Hertzian scaling (X = x/a, Y = y/b).
///
/// Field layout (everywhere in the ehl library): row-major, Y outer, X inner; node (i, j) with
/// i = 0..nx-1 along X (rolling direction) and j = 0..ny-1 along Y is element j * nx + i, i.e.
/// Field(j, i). X-lines are contiguous, which is what the line relaxation walks along.

#include <Eigen/Core>

namespace ehl {

/// Row-major 2-D array, rows = Y (j), columns = X (i).
using Field = Eigen::Array<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// Computational domain in Hertzian units: X in [x_in, x_out], Y in [-y_half, y_half] [-].
struct Domain {
    double x_in = -4.5;  ///< inlet boundary X = x/a [-] (< -1)
    double x_out = 1.5;  ///< outlet boundary X [-] (> 1)
    double y_half = 3.0; ///< half width in Y = y/b [-] (> 1)
};

/// One grid level: nx x ny nodes, spacing hx, hy, node (i, j) at (x0 + i hx, y0 + j hy).
struct Grid {
    int nx = 0;
    int ny = 0;
    double x0 = 0.0; ///< X of node i = 0 [-]
    double y0 = 0.0; ///< Y of node j = 0 [-]
    double hx = 0.0; ///< mesh size in X [-]
    double hy = 0.0; ///< mesh size in Y [-]

    double x(int i) const { return x0 + i * hx; }
    double y(int j) const { return y0 + j * hy; }
    int size() const { return nx * ny; }
};

/// Grid of n x n nodes (n = 2^k + 1, k >= 2) covering a domain; throws common::Error otherwise.
Grid make_grid(const Domain& domain, int n);

/// The next coarser grid (every second node); requires nx, ny odd and >= 5.
Grid coarsen(const Grid& fine);

/// True if n = 2^k + 1 with k >= 2.
bool is_multigrid_size(int n);

/// Validates a domain (x_in < -1, x_out > 1, y_half > 1, all finite); throws naming the field.
void validate(const Domain& domain);

} // namespace ehl
