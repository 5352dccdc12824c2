/* sections.c - the one table of the result's sections (include/wt/result.h, wt_section): each
 * section's name, the stage that writes it, whether a case may ask for it as an output (and the
 * server serves it), the export formats it offers and every one of its keys with its SI unit,
 * nested keys by their path in the section ("threshold/static_limit_mps"; the member "*" for
 * the elements of an array, include/wt/result.h).
 *
 * Read by the case parser (the names of "outputs"), by wt_run (the section names it writes), by
 * the exporters (which formats a section offers), by the server's route list, by `wt run
 * --section` and by the tests: tests/cli/test_sections.sh checks every example's result
 * against it, tests/cli/test_result_schema.sh checks schema/result.schema.json against it (the
 * same keys, each with the unit its description gives). A key's unit is the SI unit of the
 * number or of each element of the series it holds ("1" for a pure number), NULL for text,
 * flags, counts and objects; the key ends in the unit's suffix (docs/architecture.md: "m" ->
 * "_m", "m/s" -> "_mps", ...).
 */
#include <stddef.h>
#include <string.h>

#include <wt/result.h>

#define F(x) (1u << WT_FMT_##x)
#define TABLE_FORMATS (F(JSON) | F(CSV))
#define KEYS(k) k, sizeof k / sizeof *k

static const wt_section_key penetration_keys[] = {
    {"model", NULL, "trajectory model: 1dof, 3dof or 6dof"},
    {"outcome", NULL, "stopped, perforated, no_penetration or ricochet"},
    {"depth_m", "m", "penetration depth along the line of flight"},
    {"exit_velocity_mps", "m/s", "speed on leaving the target (0 when stopped)"},
    {"time_of_flight_s", "s", "time from entry to rest or exit"},
    {"lateral_deviation_m", "m", "largest distance of the centre of mass from the line of flight"},
    {"max_yaw_rad", "rad", "largest angle between the body axis and the velocity"},
    {"kinetic_energy_lost_j", "J", "kinetic energy given to the target"},
    {"entry_point_m", "m", "where the line of flight enters the target"},
    {"final_position_m", "m", "centre of mass at the end"},
    {"final_axis", NULL, "body x axis at the end (unit vector)"},
    {"work_j", "J", "work of the target's forces"},
    {"final_yaw_flight_rad", "rad", "angle of the body axis at the end to the initial line of flight"},
    {"max_depth_time_s", "s", "time of the largest depth"},
    {"ode_steps", NULL, "integrator steps (rigid-body engine)"},
    {"rhs_evals", NULL, "right-hand side evaluations (rigid-body engine)"},
    {"orientation_drift", "1", "norm error of the orientation quaternion"},
    {"method", NULL, "closed_form or surface"},
    {"threshold_velocity_mps", "m/s", "penetration threshold by the case's method"},
    {"threshold", NULL, "the three threshold estimates (static_limit_mps, law_inverse_mps, small_depth_mps, sigma_c_pa) and the method in use (barrier when the first layer is one)"},
    {"threshold/method", NULL, "the estimate used for threshold_velocity_mps (barrier: the perforation velocity of a barrier first layer)"},
    {"threshold/static_limit_mps", "m/s", "from the static resistance"},
    {"threshold/law_inverse_mps", "m/s", "from inverting the law at one presented diameter"},
    {"threshold/small_depth_mps", "m/s", "from the small-depth model"},
    {"threshold/sigma_c_pa", "Pa", "critical stress of the small-depth model"},
    {"barrier", NULL, "the first layer as a barrier: material, thickness_m, pressure_pa, energy_density_jpm2, perforation_velocity_mps, residual_velocity_mps, perforated_at_normal_incidence"},
    {"barrier/material", NULL, "barrier material"},
    {"barrier/thickness_m", "m", "layer thickness"},
    {"barrier/pressure_pa", "Pa", "failure pressure p_b of the membrane"},
    {"barrier/energy_density_jpm2", "J/m2", "energy per presented area to perforate"},
    {"barrier/perforation_velocity_mps", "m/s", "impact speed that just perforates"},
    {"barrier/residual_velocity_mps", "m/s", "speed after perforation at the impact speed (0 below the perforation speed)"},
    {"barrier/perforated_at_normal_incidence", NULL, "the impact speed exceeds the perforation speed"},
    {"kinetic_energy_j", "J", "impact kinetic energy"},
    {"layers", NULL, "per material crossed: entry/exit depth, velocity, time and the scaled coefficients"},
    {"layers/*/material", NULL, "material of the layer or region"},
    {"layers/*/region", NULL, "name of the target region"},
    {"layers/*/entry_depth_m", "m", "depth where the body (centre of mass for the engine) enters it"},
    {"layers/*/exit_depth_m", "m", "depth where it leaves it"},
    {"layers/*/entry_velocity_mps", "m/s", "speed on entry"},
    {"layers/*/exit_velocity_mps", "m/s", "speed on exit"},
    {"layers/*/entry_time_s", "s", "time of entry"},
    {"layers/*/exit_time_s", "s", "time of exit"},
    {"layers/*/coefficients", NULL, "the law scaled to this material (closed form only)"},
    {"layers/*/coefficients/alpha_mps2", "m/s2", "alpha of the retardation law R(v) = alpha + beta v + gamma v^2 (seed Eq. 1-1)"},
    {"layers/*/coefficients/beta_per_s", "1/s", "beta of the retardation law"},
    {"layers/*/coefficients/gamma_per_m", "1/m", "gamma of the retardation law"},
    {"layers/*/barrier", NULL, "the segment's material is a barrier (membrane)"},
};

static const wt_section_key body_keys[] = {
    {"shape", NULL, "sphere, cylinder, cut_cylinder, disc, mesh"},
    {"mass_kg", "kg", NULL},
    {"volume_m3", "m3", NULL},
    {"density_kgpm3", "kg/m3", "null for the zero-thickness disc"},
    {"center_of_mass_m", "m", "body frame"},
    {"inertia_kgm2", "kg m2", "about the centre of mass, body axes"},
    {"presented_diameter_m", "m", "diameter of the circle of the projected area (Table 1's D)"},
    {"surface", NULL, "triangulation in the body frame: vertices_m, triangles (null for the zero-thickness disc)"},
    {"surface/vertices_m", "m", "vertices of the triangulation, body frame"},
    {"surface/triangles", NULL, "vertex indices of each triangle, counter-clockwise seen from outside"},
};

static const wt_section_key trajectory_keys[] = {
    {"t_s", "s", "sample times"},
    {"depth_m", "m", "along the line of flight"},
    {"speed_mps", "m/s", NULL},
    {"position_m", "m", "centre of mass, target frame"},
    {"velocity_mps", "m/s", NULL},
    {"angular_velocity_radps", "rad/s", "body axes"},
    {"axis_x", NULL, "body x axis (unit vectors)"},
    {"axis_y", NULL, "body y axis (unit vectors)"},
    {"yaw_rad", "rad", "body axis against the current velocity"},
    {"yaw_flight_rad", "rad", "body axis against the initial line of flight"},
    {"force_n", "N", "target frame"},
    {"moment_nm", "N m", "body axes, about the centre of mass"},
    {"work_j", "J", "cumulative work of the target's forces"},
    {"material", NULL, "material at the centre of mass"},
    {"key_point_*_m", "m", "path of each key point of the body"},
};

static const wt_section_key tract_keys[] = {
    {"s_m", "m", "arc length of each station from the entry"},
    {"centerline_m", "m", "centreline points, target frame"},
    {"r_permanent_m", "m", "permanent cavity radius"},
    {"r_temporary_max_m", "m", "largest temporary cavity radius"},
    {"r_initial_m", "m", "area-equivalent radius of the swept section"},
    {"r_reference_m", "m", "reference radius of the wall material"},
    {"r_damage_m", "m", "final radius of the outermost torn ring"},
    {"upper_m", "m", "extent of the swept section along +N"},
    {"lower_m", "m", "extent of the swept section along -N"},
    {"t_pass_s", "s", "time the centre of mass passes the station"},
    {"t_temporary_max_s", "s", "time of the largest cavity after the passage"},
    {"cutting_velocity_mps", "m/s", NULL},
    {"lateral_velocity_mps", "m/s", "wall velocity given to the lattice"},
    {"lateral_velocity_geometric_mps", "m/s", "the geometric estimate"},
    {"tangent", NULL, "path tangent (unit vectors)"},
    {"normal", NULL, "frame normal N (unit vectors)"},
    {"material", NULL, "material of each station"},
    {"length_m", "m", NULL},
    {"entry_point_m", "m", NULL},
    {"exit_point_m", "m", NULL},
    {"perforated", NULL, NULL},
    {"lateral_method", NULL, "auto, geometric or fraction (resolved)"},
    {"envelope", NULL, "surface or key_points"},
    {"section", NULL, "swept cross-sections: angle_rad and r_m per station"},
    {"section/angle_rad", "rad", "centre of each angular bin, from the normal toward the binormal"},
    {"section/r_m", "m", "swept cross-section radius per station (rows) and bin"},
    {"temporary", NULL, "r(s, t_pass + tau): tau_s and r_m per station"},
    {"temporary/tau_s", "s", "time since the passage"},
    {"temporary/r_m", "m", "cavity radius r(s, t_pass + tau) per station (rows) and tau"},
    {"lattice", NULL, "spring-lattice bookkeeping (energy, steps, events)"},
    {"lattice/masses", NULL, "masses per chain of the spring lattice"},
    {"lattice/energy_input_jpm", "J/m", "energy given per unit length"},
    {"lattice/energy_error", NULL, "relative energy error per station"},
    {"lattice/max_energy_error", NULL, "largest relative energy error"},
    {"lattice/decayed", NULL, "the motion decayed before the time limit, per station"},
    {"lattice/end_time_s", "s", "end of the lattice integration per station"},
    {"lattice/steps", NULL, "integrator steps"},
    {"lattice/events", NULL, "fracture events"},
    {"reason", NULL, "null, or why the tract is empty ({code, message}: no_penetration)"},
    {"reason/code", NULL, NULL},
    {"reason/message", NULL, NULL},
};

static const wt_section_key strain_keys[] = {
    {"model", NULL, "lame"},
    {"outer", NULL, "infinite, fixed or free"},
    {"s_m", "m", "station arc lengths"},
    {"wall_radial", "1", "final strains at the cavity wall (null without tissue)"},
    {"wall_circumferential", "1", NULL},
    {"wall_axial", "1", NULL},
    {"wall_principal_radial", "1", NULL},
    {"wall_principal_circumferential", "1", NULL},
    {"wall_principal_axial", "1", NULL},
    {"wall_max_principal", "1", NULL},
    {"wall_max_principal_over_time", "1", "largest principal strain over all time"},
    {"offsets", NULL, "the same at offsets into the tissue (offset_m)"},
    {"offsets/*/radial", "1", "radial strain (final state) at each tract station"},
    {"offsets/*/circumferential", "1", "hoop strain (final state) at each station"},
    {"offsets/*/axial", "1", "axial strain (final state) at each station"},
    {"offsets/*/principal_radial", "1", "principal (logarithmic) radial strain at each station"},
    {"offsets/*/principal_circumferential", "1", "principal hoop strain at each station"},
    {"offsets/*/principal_axial", "1", "principal axial strain at each station"},
    {"offsets/*/max_principal", "1", "largest principal strain of the final state at each station"},
    {"offsets/*/max_principal_over_time", "1", "largest principal strain reached at any time during the cavity's motion"},
    {"offsets/*/offset_m", "m", "offset from the wall's reference radius"},
    {"points", NULL, "strains at the case's query points"},
    {"points/*/radial", "1", "radial strain"},
    {"points/*/circumferential", "1", "hoop strain"},
    {"points/*/axial", "1", "axial strain"},
    {"points/*/principal_radial", "1", "principal radial strain"},
    {"points/*/principal_circumferential", "1", "principal hoop strain"},
    {"points/*/principal_axial", "1", "principal axial strain"},
    {"points/*/max_principal", "1", "largest principal strain, final state"},
    {"points/*/max_principal_over_time", "1", "largest principal strain at any time"},
    {"points/*/position_m", "m", "the point"},
    {"points/*/s_m", "m", "arc length of its projection on the tract"},
    {"points/*/station", NULL, "nearest station"},
    {"points/*/distance_m", "m", "distance from the centre line"},
    {"points/*/reference_radius_m", "m", "reference radius of the material there"},
    {"points/*/offset_m", "m", "offset from the wall's reference radius"},
    {"points/*/inside_cavity", NULL, "inside the permanent cavity"},
    {"points/*/beyond_tract", NULL, "its projection falls off the tract's ends (always true without a tract)"},
    {"reason", NULL, "null, or why there are no strains ({code, message})"},
    {"reason/code", NULL, NULL},
    {"reason/message", NULL, NULL},
};

static const wt_section_key bleeding_keys[] = {
    {"t_s", "s", NULL},
    {"pressure_lv_pa", "Pa", "left-ventricular pressure"},
    {"activation", "1", "0..1"},
    {"flow_m3ps", "m3/s", "bleed flow into the pericardium"},
    {"flow_always_open_m3ps", "m3/s", "through the rigid, always-open tract"},
    {"conductance_m3ppas", "m3/(Pa s)", NULL},
    {"aperture_min_m", "m", "smallest aperture (null without a path)"},
    {"open", NULL, "1 where the tract passes flow"},
    {"open_fraction", "1", NULL},
    {"volume_lost_m3", "m3", NULL},
    {"volume_lost_always_open_m3", "m3", NULL},
    {"duration_s", "s", NULL},
    {"mean_flow_m3ps", "m3/s", NULL},
    {"beats", NULL, NULL},
    {"period_s", "s", NULL},
    {"pericardial_pressure_pa", "Pa", NULL},
    {"wall_shear_modulus_pa", "Pa", NULL},
    {"blood_viscosity_pas", "Pa s", NULL},
    {"blood_density_kgpm3", "kg/m3", NULL},
    {"export_interval_s", "s", "interval of the Pulse / BioGears actions"},
    {"compartment", NULL, "BioGears compartment (one with a bleed path)"},
    {"engine_time_step_s", "s", "the physiology engines' step the exports are made for"},
    {"pulse_compartment", NULL, "Pulse Hemorrhage compartment"},
    {"pulse_patient_file", NULL, "Pulse PatientConfiguration PatientFile"},
    {"biogears_patient_file", NULL, "BioGears InitialParameters PatientFile"},
    {"connected", NULL, "the tract joins the cavity to the outside"},
    {"blind_walls", NULL, "wall crossings without a path"},
    {"walls", NULL, "the bleeding paths' nodes"},
    {"walls/*/s_m", "m", "distance from the cavity"},
    {"walls/*/r_permanent_m", "m", "permanent radius"},
    {"walls/*/r_damage_m", "m", "damage radius"},
    {"walls/*/xi", NULL, "s_m / length_m"},
    {"walls/*/length_m", "m", "wall thickness along the tract"},
    {"reason", NULL, "null, or why the flow is zero ({code, message}: no_penetration, no_bleeding_path)"},
    {"reason/code", NULL, NULL},
    {"reason/message", NULL, NULL},
};

static const wt_section_key waves_keys[] = {
    {"model", NULL, "the wave model"},
    {"frequencies_hz", "Hz", "eigenfrequencies"},
    {"stations", NULL, "per station: r_m, z_m, theta_rad, t_s, u_m, w_m, sigma_*_pa, tau_rz_pa"},
    {"stations/*/r_m", "m", "radius"},
    {"stations/*/z_m", "m", "axial position"},
    {"stations/*/theta_rad", "rad", "angle"},
    {"stations/*/t_s", "s", "time"},
    {"stations/*/u_m", "m", "radial displacement, positive outward"},
    {"stations/*/w_m", "m", "axial displacement"},
    {"stations/*/sigma_rr_pa", "Pa", "radial stress, positive in tension"},
    {"stations/*/sigma_tt_pa", "Pa", "hoop stress"},
    {"stations/*/sigma_zz_pa", "Pa", "axial stress"},
    {"stations/*/tau_rz_pa", "Pa", "shear stress r-z"},
    {"stations/*/p_pa", "Pa", "pressure -(trace sigma)/3"},
    {"stations/*/p_bore_pa", "Pa", "pressure at the bore"},
    {"stations/*/u_dot_mps", "m/s", "radial velocity"},
    {"stations/*/w_dot_mps", "m/s", "axial velocity"},
    {"stations/*/v_m", "m", "circumferential displacement"},
    {"stations/*/tau_rt_pa", "Pa", "shear stress r-theta"},
    {"stations/*/sigma_tt_bc_pa", "Pa", "hoop stress at the bore from the boundary condition"},
    {"modes", NULL, "the modal basis used and its convergence"},
    {"modes/axial", NULL, "axial modes"},
    {"modes/radial", NULL, "radial modes"},
    {"modes/harmonics", NULL, "circumferential harmonics"},
    {"modes/static_terms", NULL, "static correction terms"},
    {"modes/converged", NULL, "the histories converged to the tolerance"},
    {"modes/change", NULL, "last relative change of the histories"},
    {"modes/relative_change", NULL, "last relative change"},
    {"modes/tolerance", NULL, "requested tolerance"},
    {"modes/travel_time_s", "s", "wave travel time"},
    {"modes/collocation_step_s", "s", "collocation step"},
    {"modes/damping_ratios", NULL, "modal damping ratios"},
    {"modes/method", NULL, "solution method of the circumferential model"},
    {"modes/sector_elements", NULL, "finite elements around the symmetry sector"},
    {"modes/radial_elements", NULL, "finite elements through the wall"},
    {"modes/sector_rad", "rad", "angle of the symmetry sector"},
    {"modes/time_steps", NULL, "explicit time steps"},
    {"wave_speed_mps", "m/s", "per radial segment"},
    {"rings", NULL, "loaded rings of the axisymmetric model"},
    {"rings/z1_m", "m", "ring start"},
    {"rings/z2_m", "m", "ring end"},
    {"rings/pressure_pa", "Pa", "ring load histories"},
    {"rings/shear_pa", "Pa", "ring shear load histories"},
    {"rings/u_centre_m", "m", "ring centre radial displacement histories"},
    {"rings/w_centre_m", "m", "ring centre axial displacement histories"},
    {"peak", NULL, "radial profile of the peak stresses"},
    {"peak/r_m", "m", "radius"},
    {"peak/pressure_pa", "Pa", "peak pressure"},
    {"peak/sigma_rr_pa", "Pa", "peak radial stress"},
    {"peak/tau_rz_pa", "Pa", "peak shear stress"},
    {"peak_pressure", NULL, "peak-pressure map of the axisymmetric model"},
    {"peak_pressure/r_m", "m", "radius"},
    {"peak_pressure/peak_pressure_pa", "Pa", "peak pressure at each radius"},
    {"peak_pressure/threshold_pa", "Pa", "threshold"},
    {"peak_pressure/volume_above_threshold_m3", "m3", "volume where the peak pressure exceeds the threshold"},
    {"peak_pressure/volume_m3", "m3", "volume mapped"},
    {"peak_pressure/falloff_exponent", NULL, "exponent of the peak-pressure fall-off with radius"},
    {"peak_pressure/grid", NULL, "map grid (radial, axial)"},
    {"area_above_threshold_m2", "m2", NULL},
    {"trajectory", NULL, "how the trajectory drove the wall"},
    {"trajectory/body", NULL, "body shape"},
    {"trajectory/wall_motion", NULL, "how the wall is driven"},
    {"trajectory/nose_radius_m", NULL, "m"},
    {"trajectory/profile_length_m", NULL, "m"},
    {"trajectory/max_wall_displacement_m", NULL, "m"},
    {"trajectory/entry_m", NULL, "m"},
    {"trajectory/depth_at_end_m", NULL, "m"},
    {"trajectory/samples", NULL, "trajectory samples used"},
};

static const wt_section_key retardation_keys[] = {
    {"reference", NULL, "reference calibration"},
    {"reference_coefficients", NULL, "alpha_mps2, beta_per_s, gamma_per_m"},
    {"reference_coefficients/alpha_mps2", "m/s2", "alpha of the retardation law R(v) = alpha + beta v + gamma v^2 (seed Eq. 1-1)"},
    {"reference_coefficients/beta_per_s", "1/s", "beta of the retardation law"},
    {"reference_coefficients/gamma_per_m", "1/m", "gamma of the retardation law"},
    {"reference_diameter_m", "m", NULL},
    {"reference_mass_kg", "kg", NULL},
    {"reference_target", NULL, "reference target material"},
    {"beta_scaling", NULL, "viscosity or shear_modulus"},
    {"calibration", NULL, "the fit of the case's data"},
    {"calibration/alpha_mps2", "m/s2", "fitted alpha"},
    {"calibration/beta_per_s", "1/s", "fitted beta"},
    {"calibration/gamma_per_m", "1/m", "fitted gamma"},
    {"calibration/rms_residual_m", "m", "root-mean-square depth residual"},
    {"calibration/covariance", NULL, "covariance of (alpha, beta, gamma), SI units squared"},
    {"calibration/residual_m", "m", "depth residual of each calibration point"},
};

static const wt_section_key solver_keys[] = {
    {"version", NULL, NULL},
    {"git_commit", NULL, NULL},
    {"build_flags", NULL, NULL},
    {"gsl_version", NULL, NULL},
    {"dof", NULL, NULL},
    {"ode_steps", NULL, NULL},
    {"rhs_evals", NULL, NULL},
    {"modes", NULL, NULL},
};

/* Outputs first, in the bit order of a case's outputs (WT_SECTION_PENETRATION ...). */
#define SECTION_LIST(X)                                                                                    \
    X("penetration", "trajectory", 1, TABLE_FORMATS, penetration_keys)                                     \
    X("body", "projectile", 1, TABLE_FORMATS, body_keys)                                                   \
    X("trajectory", "trajectory", 1, TABLE_FORMATS | F(VTK) | F(TAR), trajectory_keys)                     \
    X("tract", "tract (cavity, lattice)", 1, TABLE_FORMATS | F(VTK) | F(STL) | F(TAR), tract_keys)         \
    X("strain", "tract (strain)", 1, TABLE_FORMATS | F(VTK), strain_keys)                                  \
    X("bleeding", "tract (heart)", 1, TABLE_FORMATS | F(PULSE) | F(BIOGEARS), bleeding_keys)               \
    X("waves", "waves", 1, TABLE_FORMATS, waves_keys)                                                      \
    X("retardation", "trajectory (retardation law)", 0, TABLE_FORMATS, retardation_keys)                   \
    X("solver", "wt_run", 0, TABLE_FORMATS, solver_keys)

#define ROW(name, stage, output, formats, keys) {name, stage, output, formats, KEYS(keys)},
static const wt_section table[] = {SECTION_LIST(ROW)};
#define NAME_IF_OUTPUT(name, stage, output, formats, keys) output ? name : NULL,
static const char *const output_names[] = {SECTION_LIST(NAME_IF_OUTPUT) NULL};

_Static_assert(sizeof table / sizeof *table == WT_SECTION_COUNT, "one row per wt_section_id");

const wt_section *wt_section_at(size_t i) { return i < WT_SECTION_COUNT ? &table[i] : NULL; }

const wt_section *wt_section_find(const char *name)
{
    for (size_t i = 0; name && i < WT_SECTION_COUNT; i++)
        if (strcmp(table[i].name, name) == 0) return &table[i];
    return NULL;
}

const char *const *wt_output_names(void) { return output_names; }

int wt_section_offers(const wt_section *s, wt_format f)
{
    return s && (unsigned)f < WT_FMT_COUNT && (s->formats & (1u << f)) != 0;
}
