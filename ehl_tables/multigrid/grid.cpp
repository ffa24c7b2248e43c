#include "ehl_tables/multigrid/grid.hpp"

#include "common/core/error.hpp"

#include <string>

namespace ehl {

bool is_multigrid_size(int n) {
    if (n < 5) return false;
    const int m = n - 1;
    return (m & (m - 1)) == 0;
}

void validate(const Domain& d) {
    common::require_range("domain.x_in", d.x_in, -1e3, -1.0);
    common::require_range("domain.x_out", d.x_out, 1.0, 1e3);
    common::require_range("domain.y_half", d.y_half, 1.0, 1e3);
}

Grid make_grid(const Domain& domain, int n) {
    validate(domain);
    if (!is_multigrid_size(n) || n > 4097)
        throw common::Error("grid = " + std::to_string(n) + " points per side is not 2^k + 1 in [5, 4097]");
    Grid g;
    g.nx = n;
    g.ny = n;
    g.x0 = domain.x_in;
    g.y0 = -domain.y_half;
    g.hx = (domain.x_out - domain.x_in) / (n - 1);
    g.hy = 2.0 * domain.y_half / (n - 1);
    return g;
}

Grid coarsen(const Grid& f) {
    if (f.nx < 5 || f.ny < 5 || f.nx % 2 == 0 || f.ny % 2 == 0)
        throw common::Error("grid " + std::to_string(f.nx) + " x " + std::to_string(f.ny) +
                            " cannot be coarsened (needs odd sizes >= 5)");
    Grid c = f;
    c.nx = (f.nx + 1) / 2;
    c.ny = (f.ny + 1) / 2;
    c.hx = 2.0 * f.hx;
    c.hy = 2.0 * f.hy;
    return c;
}

} // namespace ehl
