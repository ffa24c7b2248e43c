#pragma once
/// Grid transfers of the FAS multigrid (vertex-centred grids, coarse node (I, J) = fine node (2I, 2J)).

#include "ehl_tables/multigrid/grid.hpp"

namespace ehl {

/// Injection: coarse(J, I) = fine(2J, 2I).
void inject(const Field& fine, Field& coarse);

/// Full weighting (1/16)[1 2 1; 2 4 2; 1 2 1] onto the interior coarse nodes; boundary set to 0.
void restrict_full_weighting(const Field& fine, Field& coarse);

/// Bilinear interpolation of a coarse field, added to the fine field times `scale`.
void interpolate_bilinear_add(const Field& coarse, Field& fine, double scale = 1.0);

/// Cubic (4-point Lagrange, separable) interpolation coarse -> fine (FMG start), quadratic next to
/// the boundary; result overwrites `fine`.
void interpolate_cubic(const Field& coarse, Field& fine);

/// Bilinear interpolation of a field on grid `from` at the nodes of grid `to` (any sizes, domains);
/// points outside `from` get 0. Used to start from another solution (continuation).
void resample_bilinear(const Grid& from, const Field& src, const Grid& to, Field& dst);

} // namespace ehl
