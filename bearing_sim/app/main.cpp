//                    bearing_sim: lubricated ball-bearing dynamics
//
// Compile with: cmake --preset release && cmake --build --preset release
//               (the executable is build/release/bearing_sim/bearing_sim)
//
// Sample runs:  bearing_sim run configs/6202.toml --out results/6202
//               bearing_sim static configs/6202.toml --set operating.axial_load=100 --out results/6202_100N
//               bearing_sim modes configs/6202.toml --set ring.model=rigid --json --out results/6202_rigid
//               bearing_sim sweep configs/6202.toml --set contact.stiffness=dynamic
//                           --out results/6202/dynamic
//               bearing_sim sweep configs/6202.toml --set contact.damping=table
//                           --set analysis.modal_damping=dynamic --out results/6202/damping/dynamic
//               bearing_sim contact configs/6202.toml --out results/6202/contact
//               bearing_sim transient configs/6202.toml --set operating.axial_load=100
//                           --set contact.damping=fixed --set contact.damping_value=100
//                           --set transient.duration=0.2 --out results/6202_transient
//               bearing_sim keys
//               bearing_sim fields
//
// Description:  The online stage of the pipeline. A deep-groove ball bearing (TOML config: geometry,
//               materials, lubricant, loads, speed) is modelled as balls between a rigid inner ring and
//               the outer ring (flexible: Fourier-axisymmetric finite elements reduced by component mode
//               synthesis; or rigid), connected by nonlinear contact springs and dampers: dry Hertz, the
//               paper's corrected EHL fits, or the HDF5 table written by the offline stage (ehl_tables).
//               `static` finds the equilibrium under the loads, `modes` the undamped eigenfrequencies,
//               `sweep` follows every mode over the shaft speed lubricated and dry (the paper's Figures
//               10-12), `run` does what the config's [analysis] section asks, `contact` reports the
//               ball-raceway contacts of the rigid-ring bearing (Figure 5), `transient` integrates the
//               bearing under a random force and estimates the modal damping from the mobilities
//               (Table 2, Figure 13). Results are CSV and HDF5 files (--out, with the effective
//               configuration); --json prints the result on stdout. `keys` lists the config keys,
//               `fields` the output fields.

#include "bearing_sim/app/bearing_sim_app.hpp"
#include "common/core/error.hpp"

#include <exception>
#include <iostream>

int main(int argc, char** argv) {
    try {
        return bearing::run_bearing_sim(argc, argv);
    } catch (const common::Error& e) {
        std::cerr << "bearing_sim: error: " << e.what() << "\n";
    } catch (const std::exception& e) {
        std::cerr << "bearing_sim: internal error: " << e.what() << "\n";
    }
    return 1;
}
