#pragma once
/// Full-approximation-scheme multigrid cycle of the EHL equations (discretization.hpp) on a hierarchy of
/// grids: FAS for Reynolds, the film equation (coarse-grid film = injected fine film at the injected
/// pressure) and the load equation; line relaxation (relaxation.hpp); coarse-grid correction masked at
/// the cavitation boundary; outer secant update of Delta. Shared by the steady solver and (later) the
/// transient one, which sets the squeeze and load-equation hooks of the finest Level before cycling.

#include "ehl_tables/multigrid/relaxation.hpp"
#include "ehl_tables/steady/discretization.hpp"

#include <memory>
#include <vector>

namespace ehl {

/// Settings of the cycle (see SteadyProblem for their meaning and defaults).
struct CycleParams {
    int coarse_grid = 17;           ///< points per side of the coarsest grid [-]
    int pre_sweeps = 1;             ///< relaxation sweeps before the coarse-grid correction [-]
    int post_sweeps = 1;            ///< relaxation sweeps after it [-]
    int gamma = 1;                  ///< 1 V-cycle, 2 W-cycle [-]
    int coarse_iterations = 60;     ///< sweeps (with optional Delta update) on the coarsest grid [-]
    double delta_relax = 0.1;       ///< Delta update on the coarsest grid inside the cycle [-]
    bool delta_in_cycle = false;    ///< Delta updated inside the cycle (else by delta_update) [-]
    double delta_outer_relax = 0.7; ///< relaxation of the secant Delta update [-]
    double delta_min_slope = 0.05;  ///< lower bound of d(load)/d(Delta) in the secant update [-]
    bool thick_film =
        false; ///< estimated film > 30 (light load): the floor falls to 0.5/|Delta| when Delta < -10
    bool correction_mask_neighbours = true; ///< no coarse-grid correction next to cavitation
    bool line_search = false;        ///< damp/reject coarse-grid corrections that increase the fine residual
    double line_search_growth = 1.0; ///< accepted growth factor of the fine residual [-]
    RelaxParams relax;               ///< relaxation tuning
};

/// Grid hierarchy with the FAS cycle. Level 0 is the coarsest, levels().back() the finest.
class FasSolver {
public:
    FasSolver(const CycleParams& p, const Physics& ph, const Grid& fine);

    Level& top() { return *lv.back(); }
    int ntop() const { return static_cast<int>(lv.size()) - 1; }

    /// H, rho, eps of a level from its P and Delta.
    void refresh(Level& l);
    /// H and eps after a change of Delta (or htau) only, P unchanged since the last refresh or sweep:
    /// reuses the stored deformation and mobility (no convolution, no viscosity law).
    void refresh_delta(Level& l);
    /// One relaxation sweep (work counted in finest-grid sweeps).
    void sweep(Level& l);
    /// Outer load-balance iteration on the current finest level (secant on load(Delta)).
    void delta_update(Level& f);
    void reset_secant() { sec_have = false; }
    /// `iterations` sweeps on a level, with the in-cycle Delta update if update_delta.
    void coarse_solve(Level& l, int iterations, bool update_delta);
    /// One FAS cycle with level k as the finest grid (its f, force_rhs, hooks are the equations solved).
    void cycle(int k);

    CycleParams pb;
    Physics phys; ///< may be replaced between cycles (load ramp); all levels share it
    std::vector<std::unique_ptr<Level>> lv;
    double work = 0.0; ///< relaxation work so far [finest-grid sweeps]

private:
    LineRelaxer relaxer;
    double finest_size = 1.0;
    double sec_delta = 0.0, sec_res = 0.0;
    bool sec_have = false;
};

} // namespace ehl
