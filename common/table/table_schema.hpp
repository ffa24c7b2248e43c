#pragma once
/// Schema of the EHL contact tables written by `ehl_tables sweep` and read by the table contact law:
/// one definition of dataset paths, attribute names, units and status codes, shared by the writer and the
/// reader. Arrays are row-major with dimensions (kappa, L, M): M varies fastest.

#include <cstddef>
#include <cstdint>

namespace common::table {

/// Version of this schema, stored as the root attribute `schema_version`; readers refuse other versions.
inline constexpr std::int64_t schema_version = 1;
/// Root attribute `format` identifying the file type.
inline constexpr const char* format_name = "ehl-bearing contact table";

/// Integrity seal: a table file starts with an HDF5 user block of seal_block bytes (ignored by HDF5 and
/// h5py) holding "<seal_magic>\nbytes <file size>\nfnv1a64 <16 hex digits>\n", the FNV-1a hash of every
/// byte after the block. Readers verify it before HDF5 parses anything, so a corrupt or truncated table is
/// a clear error instead of undefined behaviour inside the HDF5 library.
inline constexpr std::size_t seal_block = 512;
inline constexpr const char* seal_magic = "EHLB-TABLE-SEAL 1";

// Axes [-], strictly increasing.
inline constexpr const char* axis_M = "/axes/M";         ///< Moes load parameter M [-]
inline constexpr const char* axis_L = "/axes/L";         ///< Moes lubricant parameter L [-]
inline constexpr const char* axis_kappa = "/axes/kappa"; ///< ellipticity a/b [-]

// Steady (stiffness) results, dims (kappa, L, M).
inline constexpr const char* delta_inf = "/stiffness/delta_inf"; ///< Delta_inf = delta/c at equilibrium [-]
inline constexpr const char* hc = "/stiffness/hc";               ///< central film H(0,0) = h/c [-]
inline constexpr const char* hmin = "/stiffness/hmin";           ///< minimum film h/c [-]
inline constexpr const char* pmax = "/stiffness/pmax";           ///< maximum pressure p/p_h [-]
inline constexpr const char* status = "/stiffness/status";       ///< CaseStatus code (int32)
inline constexpr const char* residual = "/stiffness/residual";   ///< final Reynolds residual [-]
inline constexpr const char* wall_s = "/stiffness/wall_s";       ///< wall time of the case [s]

// Transient (damping) results, dims (kappa, L, M), written by the damping jobs of the sweep.
inline constexpr const char* damping_C = "/damping/C";           ///< dimensionless damping C (eq 9) [-]
inline constexpr const char* damping_status = "/damping/status"; ///< CaseStatus code (int32)
inline constexpr const char* damping_numerical =
    "/damping/numerical_error";                                    ///< estimated numerical part of C [-]
inline constexpr const char* damping_fit_rms = "/damping/fit_rms"; ///< rms misfit of the eq 8 fit [-]
inline constexpr const char* damping_estimate_grid =
    "/damping/estimate_grid"; ///< grid of the spatial error estimate (int32; 0 = none; optional) [-]
inline constexpr const char* damping_group = "/damping";
inline constexpr const char* attr_omega = "omega"; ///< on /damping: Omega of the runs [-]

// Forced-oscillation (impedance) results, dims (kappa, L, M, w), w fastest: the dynamic stiffness k(w) and
// damping C(w) of the contact (ehl_tables/impedance/contact_impedance.hpp); the node w = 0 is the steady
// low-frequency limit (k0, C0).
inline constexpr const char* impedance_group = "/impedance";
inline constexpr const char* axis_w = "/impedance/w";      ///< angular frequency w (unit T = 2a/u_s) [-]
inline constexpr const char* impedance_k = "/impedance/k"; ///< dynamic stiffness dI/dDelta [-]
inline constexpr const char* impedance_C = "/impedance/C"; ///< damping C(w) (eq 8 convention) [-]
inline constexpr const char* impedance_status = "/impedance/status"; ///< CaseStatus code (int32)
inline constexpr const char* attr_amplitude = "amplitude"; ///< on /impedance: A of Delta_inf + A sin(w T) [-]
inline constexpr const char* attr_impedance_grid = "grid"; ///< on /impedance: grid of the forced runs

// Root attributes.
inline constexpr const char* attr_schema_version = "schema_version";
inline constexpr const char* attr_format = "format";
inline constexpr const char* attr_program_version = "program_version";
inline constexpr const char* attr_git_commit = "git_commit";
inline constexpr const char* attr_created = "created";           ///< ISO 8601 UTC
inline constexpr const char* attr_grid = "grid";                 ///< points per side of the finest grid
inline constexpr const char* attr_domain_rule = "domain_rule";   ///< text of the inlet/outlet rule
inline constexpr const char* attr_viscosity = "viscosity";       ///< roelands | barus
inline constexpr const char* attr_density = "density";           ///< dowson-higginson | incompressible
inline constexpr const char* attr_z = "z";                       ///< Roelands z [-]
inline constexpr const char* attr_p0 = "p0";                     ///< Roelands p0 [Pa]
inline constexpr const char* attr_alpha_ref = "alpha_ref";       ///< closure p_h = alpha_bar/alpha_ref [1/Pa]
inline constexpr const char* attr_sweep_config = "sweep_config"; ///< full text of the sweep config
inline constexpr const char* failures =
    "/stiffness/failures"; ///< text dataset: one line per failed case with its reason
// Per-dataset attributes.
inline constexpr const char* attr_unit = "unit";
inline constexpr const char* attr_meaning = "meaning";

/// Status of one table case.
enum class CaseStatus : std::int32_t {
    not_computed = -1, ///< never run (incomplete table)
    converged = 0,     ///< solver converged
    max_cycles = 1,    ///< cycle limit before the tolerances
    diverged = 2,      ///< non-finite or exploding iterate
    invalid_input = 3, ///< parameters out of the solver's range
    flagged = 4,       ///< computed but rejected by a quality flag (e.g. numerical damping > 20 % of C)
};

/// Text of a status code.
const char* to_string(CaseStatus s);

} // namespace common::table
