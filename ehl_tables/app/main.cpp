//                                 ehl_tables
//
// Sample runs (from the repository root):
//   ehl_tables solve --M 200 --L 10 --kappa 1 --grid 129 --json
//   ehl_tables solve --M 1000 --L 5 --kappa 0.22 --grid 129 --out case.h5
//   ehl_tables solve --set M=50 --set solver.max_cycles=60
//   ehl_tables transient --M 200 --L 10 --kappa 1 --grid 65 --t-end 2 --json
//   ehl_tables transient --M 100 --L 10 --grid 65 --t-end 4 --error-estimate --out run.h5
//   ehl_tables impedance --M 200 --L 10 --kappa 1 --grid 65 --w 1,2 --fit-periods 1 --json
//   mpirun -n 2 ehl_tables sweep configs/sweep_default.toml --set axes.M_min=10 --set axes.M_max=100
//              --set axes.M_count=3 --set "axes.L=[5.0, 10.0]" --set "axes.kappa=[0.22, 1.0]"
//              --set solver.grid=33 --set solver.fine_grid=0 --set damping.enabled=false
//              --set impedance.enabled=false --out small.h5
//   ehl_tables info configs/tables/ehl_default.h5
//   ehl_tables fit configs/tables/ehl_default.h5 --M-min 10 --M-max 1000
//   ehl_tables lookup configs/tables/ehl_default.h5 --M 200 --L 10 --kappa 0.15 --w 1,2 --json
//
// Description:
//   The offline stage of the ball-bearing pipeline. It solves the elastohydrodynamic (EHL) point contact
//   of a lubricated ball in the Hertzian scaling of Wijnant, Wensing & van Nijen (1999): `solve` finds
//   one steady film (multigrid), `transient` releases the ball and fits the damping C of the
//   spring-damper model to its motion, `impedance` measures the dynamic stiffness k(w) and damping C(w)
//   by forced oscillation. `sweep` fills an HDF5 contact table over (M, L, kappa) from such runs, alone or
//   in parallel under mpirun; an interrupted sweep continues from its journal with the same command and
//   --resume. `info`, `fit` and `lookup` inspect a table. The bearing simulator (bearing_sim) reads the
//   table as its contact law. main() only registers the commands, runs the chosen one and reports errors.

#include "common/core/error.hpp"
#include "common/core/version.hpp"
#include "ehl_tables/app/ehl_transient_app.hpp"
#include "ehl_tables/app/heap_policy.hpp"
#include "ehl_tables/app/impedance_app.hpp"
#include "ehl_tables/app/solve_app.hpp"
#include "ehl_tables/app/table_app.hpp"

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <string>

int main(int argc, char** argv) {
    ehl::keep_freed_heap_memory();
    try {
        CLI::App app{"ehl_tables: EHL point-contact solutions (steady, transient, forced oscillation) in the "
                     "Hertzian scaling of Wijnant, Wensing & van Nijen (1999), and the HDF5 contact tables "
                     "the bearing simulator reads. `ehl_tables COMMAND --help` describes each command."};
        app.require_subcommand(1);
        app.set_version_flag("--version",
                             std::string(common::program_version()) + " (" + common::git_commit() + ")");
        ehl::SolveCommand solve(app);
        ehl::TableCommands tables(app);
        ehl::TransientCommand transient(app);
        ehl::ImpedanceCommand impedance(app);
        try {
            app.parse(argc, argv);
        } catch (const CLI::ParseError& e) {
            return app.exit(e);
        }
        if (const int rc = solve.run(); rc >= 0) return rc;
        if (const int rc = tables.run(argc, argv); rc >= 0) return rc;
        if (const int rc = transient.run(); rc >= 0) return rc;
        if (const int rc = impedance.run(); rc >= 0) return rc;
    } catch (const common::Error& e) {
        std::cerr << "ehl_tables: error: " << e.what() << "\n";
    } catch (const std::exception& e) {
        std::cerr << "ehl_tables: internal error: " << e.what() << "\n";
    }
    return 1;
}
