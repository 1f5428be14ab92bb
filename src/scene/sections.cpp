// The table of scene sections and keys: the single place where a scene key is
// declared (type, unit, default, range, meaning). Adding a component costs a
// section here, a runner and a test.
#include <cmath>
#include <filesystem>

#include "core/output.hpp"

#include "scene/schema.hpp"

namespace sedrans::scene {

namespace {
KeySpec real(std::string name, std::string unit, std::string def, double lo, double hi, std::string doc,
             bool lo_open = false, bool hi_open = false) {
  KeySpec k;
  k.name = std::move(name);
  k.type = KeyType::Real;
  k.unit = std::move(unit);
  k.default_value = std::move(def);
  k.min = lo;
  k.max = hi;
  k.min_open = lo_open;
  k.max_open = hi_open;
  k.doc = std::move(doc);
  return k;
}
KeySpec choice(std::string name, std::string def, std::vector<std::string> choices, std::string doc) {
  KeySpec k;
  k.name = std::move(name);
  k.type = KeyType::String;
  k.unit = "-";
  k.default_value = "\"" + def + "\"";
  k.choices = std::move(choices);
  k.doc = std::move(doc);
  return k;
}
KeySpec text(std::string name, std::string def, std::string doc) {
  KeySpec k;
  k.name = std::move(name);
  k.type = KeyType::String;
  k.unit = "-";
  k.default_value = "\"" + def + "\"";
  k.doc = std::move(doc);
  return k;
}
KeySpec flag(std::string name, bool def, std::string doc) {
  KeySpec k;
  k.name = std::move(name);
  k.type = KeyType::Boolean;
  k.unit = "-";
  k.default_value = def ? "true" : "false";
  k.doc = std::move(doc);
  return k;
}
// -1 allowed besides the range, meaning "automatic" (KeySpec::automatic).
KeySpec automatic(KeySpec k) {
  k.automatic = true;
  return k;
}
KeySpec integer(std::string name, std::string unit, std::string def, double lo, double hi, std::string doc) {
  KeySpec k = real(std::move(name), std::move(unit), std::move(def), lo, hi, std::move(doc));
  k.type = KeyType::Integer;
  return k;
}
constexpr double kInf = 1e308;

// Closure constants shared by every fluid section (paper eq:l, eq:l2).
std::vector<KeySpec> closure_keys() {
  return {
      // lower bound: below ~1e-300 the mixing length kappa z underflows to 0,
      // the fixed point of eq:l, and the solve refuses it after writing
      real("kappa", "-", "0.4", 1e-3, 1.0, "von Karman constant (paper: kappa ~ 0.4)", false, true),
      // upper bound: the differential closure's start value underflows to 0
      // for R_c ~ 1e308 (1e6 solves)
      real("R_c", "-", "7.0", 0.0, 1e6, "critical Reynolds number of the differential mixing length eq:l (paper: 7)", true),
  };
}
}  // namespace

const std::vector<SectionSpec>& section_specs() {
  static const std::vector<SectionSpec> specs = [] {
    std::vector<SectionSpec> v;

    SectionSpec smooth{"smooth_wall",
                       "Turbulent flow over a smooth wall in wall units (paper section 'Smooth surface', figure figUwall). "
                       "Builds no grains and no coupling.",
                       true, {}, {}};
    smooth.keys = {
        choice("closure", "differential", {"differential", "van_driest"},
               "mixing-length closure: the paper's differential eq:l or van Driest's eq:l2"),
        real("R_vD", "-", "26.0", 0.0, kInf, "van Driest damping constant of eq:l2 (paper: 26)", true),
        real("z_plus_max", "nu/u*", "1e5", 100.0, 1e9, "top of the column in wall units; the log-law intercept is read from its far field"),
    };
    for (auto& k : closure_keys()) smooth.keys.push_back(k);
    smooth.uses = {"solver", "output"};
    v.push_back(smooth);

    SectionSpec bed{"static_bed",
                    "Turbulent flow over and through a static granular bed (paper section 'Static bed', figure fig_z0). "
                    "The bed enters only through its volume-fraction profile phi(z). Builds no grains.",
                    true, {}, {}};
    bed.keys = {
        real("Re_star", "-", "10.0", 1e-3, 1e6, "shear Reynolds number Re* = d u*/nu (the static-bed solver's range)"),
        real("phi_b", "-", "0.6", 0.0, 0.74, "bed volume fraction (random close packing ~0.64; 0.74 is the densest packing of spheres)", true),
        choice("profile", "erfc", {"erfc", "file"}, "phi(z): (phi_b/2) erfc(z/w) or a measured table (z [d], phi) from profile_file"),
        real("profile_width", "d", "0.5", 0.0, 10.0, "width w of the analytic erfc profile", true),
        text("profile_file", "", "two-column table (z [d], phi) used when profile = \"file\"; z = 0 where phi = phi_b/2"),
        real("z_start", "d", "-5.0", -50.0, 0.0, "start of the integration inside the bed (paper: 4-5 grains deep)", false, true),
        real("cd_inf", "-", "0.5", 0.0, kInf, "turbulent-limit drag coefficient of CdofR", true),
        real("R_u_c", "-", "24.0", 0.0, kInf, "transitional particle Reynolds number of CdofR", true),
    };
    for (auto& k : closure_keys()) bed.keys.push_back(k);
    bed.uses = {"solver", "output"};
    v.push_back(bed);


    // ---- coupled DEM-RANS transport (src/coupling, src/diagnostics) --------
    SectionSpec tr{"transport",
                   "Steady sediment transport: a DEM bed driven by the 1D RANS column with the grains' feedback (paper "
                   "sections II-IV; figures fig1, figQ, figQZ, figTauZ, figUZ, figNU, figExt). Control parameters s, "
                   "Theta, Re in the paper's units (tab:units).",
                   true, {}, {}};
    tr.keys = {
        real("s", "-", "2.0", 1.0, 1e5, "density ratio rho_p/rho_f (paper: 2 for water, 2000 for air)", true),
        real("theta", "-", "0.3", 0.0, 10.0, "Shields number rho_f u*^2/((rho_p - rho_f) g d)", true),
        real("Re", "-", "10.0", 0.0, 1e5, "grain Reynolds number (d/nu) sqrt((s-1) g d) (paper: 10)", true),
        real("duration", "sqrt(d/g)", "100.0", 0.0, 1e6, "simulated time after the fluid is switched on (paper: ~1000)", true),
        real("target_rel_error", "-", "0.0", 0.0, 1.0,
             "stop at this relative batch-means error of every target_quantities scalar, once the steady state is "
             "detected (checked at min_duration x 1.25^k; docs/runs.md); 0: off, the run lasts duration"),
        text("target_quantities", "q_sat",
             "comma-separated summary.json scalars the target applies to: q_sat, n, u_bar, w2, u_1d"),
        automatic(real("min_duration", "sqrt(d/g)", "-1.0", 0.0, 1e6,
                       "with target_rel_error: the shortest run, and the first check; -1: duration / 5", true)),
        automatic(real("max_duration", "sqrt(d/g)", "-1.0", 0.0, 1e6,
                       "with target_rel_error: the longest run (stop_reason max_duration); -1: duration", true)),
        real("sample_interval", "sqrt(d/g)", "0.05", 1e-4, 100.0, "time between diagnostic samples"),
        integer("blocks", "-", "20", 2, 1000, "time blocks of the profile averages (error bars of lambda, z0)"),
        integer("batches", "-", "10", 2, 1000, "batches of the steady-state tests and of q_sat_err_batch_means (error bars: tau_int)"),
        automatic(real("exchange_start", "sqrt(d/g)", "-1.0", 0.0, 1e6, "t_E of the exchange ensemble (figExt); -1: 0.4 duration")),
        automatic(real("log_z_min", "d", "-1.0", 0.0, 1e6, "bottom of the log region for z0; -1: max(20 d, 3 x transport-layer top)", true)),
        automatic(real("log_z_max", "d", "-1.0", 0.0, 1e7, "top of the log region for z0; -1: 10 log_z_min", true)),
        integer("threads", "-", "1", 1, 256, "DEM threads"),
        real("initial_kick", "sqrt(g d)", "0.0", 0.0, 1e3,
             "launch the surface grains at t = 0 with velocity (kick, kick/2): starts saltation below the static threshold (air)"),
        real("vtk_interval", "sqrt(d/g)", "0.0", 0.0, 1e6,
             "time between snapshots for ParaView: DIR/snapshots.pvd lists vtk/grains_NNNNN.vtu and vtk/fluid_NNNNN.vtu "
             "against the clock of timeseries.dat (docs/output.md); 0: none"),
        real("checkpoint_interval", "sqrt(d/g)", "50.0", 0.0, 1e6,
             "time between checkpoints DIR/checkpoint.bin (continue with sedrans run --resume DIR; also written on "
             "SIGINT/SIGTERM); 0: none"),
        text("start_from", "",
             "continuation: a checkpoint file (or a run folder holding checkpoint.bin) of a run on the same box "
             "and grains; its grains, contacts and bed reference are the start instead of a bed at rest, the fluid "
             "is solved afresh for this scene's Theta, the clock starts at 0 and the steady-state detector decides "
             "where averaging begins (initial_kick is not applied); empty: a bed at rest"),
        flag("end_checkpoint", false,
             "also write DIR/checkpoint.bin at the run's end: the state a continuation (start_from) starts from"),
        // steps of Theta (ThetaSquareWave, transport_case.hpp; docs/scenes.md)
        real("theta_step", "-", "0.0", 0.0, 10.0,
             "steps of the Shields number, a flume's or wind tunnel's step experiment: from step_start on, Theta "
             "switches between transport.theta and theta_step every step_interval (a square wave; timeseries.dat "
             "gets the imposed Theta as a column); 0: off, Theta stays transport.theta"),
        real("step_start", "sqrt(d/g)", "0.0", 0.0, 1e6,
             "with theta_step: time of the first switch to theta_step (below duration; rounded to a whole "
             "sample_interval, as every switch)"),
        automatic(real("step_interval", "sqrt(d/g)", "-1.0", 0.0, 1e6,
                       "with theta_step: time between two switches, half the period of the square wave (at least "
                       "sample_interval); -1: a single step, Theta stays theta_step", true)),
    };
    for (auto& k : tr.keys)  // (added with the target error, continuation and steps; at their defaults the run is unchanged)
      k.hashed_at_default = !(k.name == "target_rel_error" || k.name == "target_quantities" || k.name == "min_duration" ||
                              k.name == "max_duration" || k.name == "start_from" || k.name == "end_checkpoint" ||
                              k.name == "theta_step" || k.name == "step_start" || k.name == "step_interval");
    tr.uses = {"grains", "contact", "coupling"};
    // channel: an open channel on a slope instead of the boundary layer;
    // fluctuations: the optional turbulent fluctuation model where it exists
    // inflow: the zero-flux inflow of the direct L_sat measurement (inflow_run.hpp)
    tr.optional_uses = {"physical", "channel", "fluctuations", "inflow"};
    v.push_back(tr);

    SectionSpec st{"settling",
                   "A single grain settling in still fluid (no contacts): terminal velocity against the models/ "
                   "settling solution (eq:drag with CdofR against buoyant weight, eq:arch).",
                   true, {}, {}};
    st.keys = {
        real("s", "-", "2.0", 1.0, 1e5, "density ratio rho_p/rho_f", true),
        real("Re", "-", "10.0", 0.0, 1e5, "grain Reynolds number (d/nu) sqrt((s-1) g d)", true),
        real("diameter", "d", "1.0", 1e-3, 10.0, "grain diameter (below 1e-3 d its Reynolds number underflows)"),
        automatic(real("duration", "sqrt(d/g)", "-1.0", 0.0, 1e6, "simulated time; -1: 12 velocity-relaxation times", true)),
        real("cd_inf", "-", "0.5", 0.0, kInf, "turbulent-limit drag coefficient of CdofR", true),
        real("R_u_c", "-", "24.0", 0.0, kInf, "transitional particle Reynolds number of CdofR"),
        real("tolerance", "-", "0.01", 0.0, 1.0, "accepted relative error of the terminal velocity", true),
    };
    st.optional_uses = {"physical"};
    v.push_back(st);

    // ---- SI inputs (converted once, models/conversions.hpp) ----------------
    SectionSpec ph{"physical",
                   "The grain, the fluid and the flow in SI units, instead of the dimensionless keys they replace "
                   "([transport] s, theta, Re; [settling] s, Re; giving both is an error). Converted once into s = "
                   "rho_p/rho_f, Theta = rho_f u*^2/((rho_p - rho_f) g d), Re = (d/nu) sqrt((s-1) g d) "
                   "(models/conversions.hpp); scene.resolved.toml shows the derived values and summary.json adds the "
                   "results in SI. A transport scene gives u_star or shear_stress; a settling scene neither.",
                   false, {}, {}};
    ph.keys = {
        real("d", "m", "", 0.0, 1.0, "grain diameter (quartz sand 6.25e-5 to 2e-3 m)", true),
        real("rho_p", "kg/m^3", "", 0.0, 1e5, "grain density (quartz 2650)", true),
        real("rho_f", "kg/m^3", "", 0.0, 1e5, "fluid density (air at 20 C 1.204; water at 10 C 999.7, at 20 C 998.2)", true),
        real("nu", "m^2/s", "", 0.0, 1.0,
             "fluid kinematic viscosity (air at 20 C 1.516e-5; water at 10 C 1.306e-6, at 20 C 1.004e-6)", true),
        real("g", "m/s^2", "9.81", 0.0, 1e3, "gravitational acceleration", true),
        real("u_star", "m/s", "-1.0", -1.0, 1e3, "shear velocity of the flow; -1: not given (give shear_stress instead)"),
        real("shear_stress", "Pa", "-1.0", -1.0, 1e6, "bed shear stress rho_f u*^2; -1: not given (give u_star instead)"),
    };
    v.push_back(ph);

    // ---- open channel on a slope (issue 35; models/channel.hpp) ------------
    SectionSpec ch{"channel",
                   "Open-channel flow down a slope (optional for [transport]; not in the paper): gravity tilted by the "
                   "slope for the grains and the fluid, the fluid column ends at a free surface water_depth above the "
                   "bed surface (phi = phi_b/2) and is driven by the fluid's weight along the slope, tau(z) = rho_f g "
                   "sin(slope) (z_fs - z) above the grains; the mixing length of eq:l is damped by sqrt(1 - z/h) "
                   "(Nezu & Nakagawa 1993; Yade's ilm = 1). Theta = water_depth sin(slope)/(s - 1) is derived "
                   "(u*^2 = g h sin(slope)): give neither transport.theta nor physical.u_star/shear_stress. "
                   "coupling.z_top is unused.",
                   false, {}, {}};
    ch.keys = {
        real("slope", "rad", "", 0.0, 1.2, "slope angle alpha of the bed (Frey 2014: 0.1)", true),
        real("water_depth", "d", "", 0.0, 1e5, "depth of water above the bed surface (phi = phi_b/2)", true),
        real("wall_width", "d", "0.0", 0.0, 1e4,
             "lateral walls this far apart: sink f |u| u/(4 W) of fluid momentum (Maurin et al. 2015); 0: no walls"),
        choice("wall_friction", "prandtl", {"prandtl", "yade"},
               "wall friction factor: 1/sqrt(f) = 2 log10(Re_W sqrt f) - 0.8 (Prandtl-von Karman smooth walls) or "
               "2 ln(Re_W sqrt f) + 0.32 as Yade's HydroForceEngine codes it (~5x smaller f at Re_W = 1e4)"),
        real("grain_wall_mu", "-", "0.0", 0.0, 10.0,
             "friction of the box's lateral walls on the grains (quasi-2D only; a model, models/channel.hpp): "
             "-mu N v/|v| with Janssen's wall load N = 2 K P (1 - 1/s)/(phi W), P the buoyant weight of the grains "
             "above (Frey's walls, as Yade resolves them: the beads' friction 0.4); 0: none"),
        real("grain_wall_k", "-", "0.5", 0.01, 10.0,
             "Janssen's ratio K of lateral to vertical stress of grain_wall_mu (0.5: Jaky's 1 - sin 30 deg)"),
    };
    for (auto& k : ch.keys)  // (out of the scene hash at their defaults: there the run is the one without them)
      if (k.name == "grain_wall_mu" || k.name == "grain_wall_k") k.hashed_at_default = false;
    v.push_back(ch);

    // ---- zero-flux inflow: direct measurement of L_sat (inflow_run.hpp) ----
    SectionSpec in{"inflow",
                   "Optional for [transport]: a zero-flux inflow in the periodic box, the direct measurement of the "
                   "saturation length L_sat (paper, section 'Saturation length and time'; coupling/inflow.hpp). A "
                   "strip of still fluid [x0, x0 + width); upstream of it a sink takes out every grain in transport "
                   "(the catch zone), so the flux starts from zero at the strip's downstream end; the bed is fed "
                   "from below where the growing flux takes grains away; one 1D fluid column per fluid_segment. "
                   "The run lasts spin_up + transport.duration; q(x) of the growth region (from the strip to the "
                   "catch zone) is averaged over transport.duration and fitted with q_sat + (q_0 - q_sat) "
                   "exp(-x/L_sat): inflow_profile.dat, bed_level.dat, l_sat, x10, x50 in summary.json. No "
                   "checkpoint (transport.checkpoint_interval is not read); not with target_rel_error, start_from, "
                   "end_checkpoint, vtk_interval, [channel] or a rigid bed.",
                   false, {}, {}};
    in.keys = {
        real("x0", "d", "0.0", 0.0, 1e5, "upstream edge of the strip of still fluid (inside the box)"),
        real("width", "d", "20.0", 0.0, 1e5,
             "length of the strip of still fluid: its grains feel the fluid at rest (below grains.length / 2)", true),
        real("catch_length", "d", "5.0", 0.0, 1e5,
             "catch zone upstream of the strip (it reaches over the strip's upstream half): a mobile grain there "
             "above the cut or faster than v_catch is taken out (below grains.length / 4)"),
        real("cut", "d", "0.5", -1.0, 3.0, "a grain of the catch zone higher than the bed surface + cut is caught", true,
             true),
        real("v_catch", "sqrt(g*d)", "0.3", 0.0, 1e3, "a grain of the catch zone faster than this is caught", true),
        real("fixed_depth", "d", "0.5", 0.0, 1e3,
             "the bed of the strip and the catch zone deeper than this below the surface is fixed at t = 0 (else the "
             "sink digs into its own bed)"),
        flag("feed", true,
             "feed the bed from below: the base under each feed_segment is raised by the bed height the segment has "
             "lost, so that no scour hole forms where the flux grows (coupling::BedFeeder)"),
        real("feed_segment", "d", "5.0", 1.0, 1e5, "segment length of the bed feeder (at most grains.length / 4)"),
        real("feed_interval", "sqrt(d/g)", "0.05", 0.0, 1e3, "time between updates of the bed feeder", true),
        real("feed_max_rate", "d/sqrt(d/g)", "0.2", 0.0, 1e3, "fastest lift of the base by the bed feeder", true),
        real("fluid_segment", "d", "10.0", 0.0, 1e5,
             "one 1D fluid column per segment of about this length (local equilibrium, grains.length / round(grains."
             "length / fluid_segment)), so that the fluid over the entry is that of a bed without transport; 0: one "
             "horizontally averaged column (the paper's)"),
        real("spin_up", "sqrt(d/g)", "30.0", 0.0, 1e6, "time before q(x) is averaged (the averaging lasts transport.duration)"),
        real("bin", "d", "2.0", 0.0, 1e5, "bin length of q(x)", true),
        integer("batches", "-", "8", 2, 1000, "time batches of the averaging: q_err and the jackknife error of l_sat"),
        choice("fit", "whole", {"whole", "from_x50"},
               "L_sat fit over the whole profile with q_0 free (bed load), or from x_50 on with x measured from "
               "there (saltation: the splash avalanche first grows the flux as a sigmoid)"),
        real("level_segment", "d", "5.0", 0.0, 1e5, "segment length of bed_level.dat", true),
    };
    v.push_back(in);

    SectionSpec gr{"grains", "The granular bed (src/dem/bed.hpp): periodic in x, quasi-2D (L x 1 d) or 3D.", false, {}, {}};
    gr.keys = {
        choice("layout", "quasi_2d", {"quasi_2d", "periodic_3d"}, "paper: quasi-2D box L x 1 d x H"),
        real("length", "d", "100.0", 2.0, 1e5, "domain length L, periodic (paper: 1000)"),
        real("width", "d", "1.0", 1.0, 1e4, "width W: periodic width in 3D; must be 1 in quasi-2D"),
        integer("count", "-", "1500", 10, 1e8, "number of mobile grains (paper: ~15000 for L = 1000 d)"),
        real("polydispersity", "-", "0.2", 0.0, 0.5, "half-width of the uniform diameter distribution (paper: ~0.2)"),
        integer("seed", "-", "1", 0, 9.0e15, "seed of the bed placement"),
        real("relax_time", "sqrt(d/g)", "400.0", 1.0, 1e5, "longest relaxation of the bed under gravity before the flow starts"),
        choice("bed", "erodible", {"erodible", "rigid"},
               "erodible: every grain of the bed can move (paper); rigid: the count grains of the relaxed bed are "
               "frozen into a non-erodible rough bed (fixed, never moved, part of the fluid's phi and drag at rest, "
               "not of the flux) and stock mobile grains are dropped onto it (Ho et al. 2011, PRL 106, 094501)"),
        integer("stock", "-", "0", 0, 1e8,
                "mobile grains on the rigid bed (grains.bed = \"rigid\"): the finite stock of the saltation over a "
                "non-erodible bed; less than one layer (~ length/d grains in quasi-2D) leaves the floor partly bare; "
                "at most two layers (2 length width / d^2 grains): the fluid column's shooting loses the resolution "
                "of double precision under a thicker stock (src/coupling/column.cpp)"),
    };
    for (auto& k : gr.keys)  // (out of the scene hash at their defaults: there the run is the one without them)
      if (k.name == "bed" || k.name == "stock") k.hashed_at_default = false;
    v.push_back(gr);

    SectionSpec ct{"contact", "Contact law (src/dem/contact): linear spring-dashpot + Coulomb spring (paper values), or Hertz-Mindlin.", false, {}, {}};
    ct.keys = {
        choice("law", "linear", {"linear", "hertz_mindlin"},
               "contact law: linear spring-dashpot (paper) or Hertz-Mindlin (hertz_mindlin.hpp; reference engine forms only)"),
        // lower bound: at k = 10 a bed 10 d deep already overlaps by ~1 d;
        // below, the contact time (hence dt) grows without bound
        real("k", "m g/d", "5000.0", 10.0, 1e9, "normal stiffness (paper: 5000; linear law)"),
        real("gamma", "m sqrt(g/d)", "4.7", 0.0, 1e6,
             "normal damping (paper: 4.7; linear law); below 2 sqrt(k/2), the critical damping of two mean grains"),
        real("restitution", "-", "0.8626", 0.0, 1.0,
             "target restitution of two mean grains (linear: with contact_time instead of k and gamma; "
             "hertz_mindlin: at every impact speed). Default: the paper's k, gamma", true),
        real("contact_time", "sqrt(d/g)", "0.031451", 0.0, 1e3,
             "target contact time of two mean grains (linear law, with restitution instead of k and gamma)", true),
        real("hertz_modulus", "m g/d^2", "8e4", 0.0, 1e12,
             "effective Young's modulus E* (hertz_mindlin; 8e4: t_c = 0.031 sqrt(d/g) at 1 sqrt(gd))", true),
        real("poisson", "-", "0.3", 0.0, 0.5, "Poisson's ratio, for the Mindlin tangential stiffness (hertz_mindlin)",
             false, true),
        real("mu", "-", "0.5", 0.0, 10.0, "Coulomb friction coefficient (paper: 0.5)"),
        // 20: the cheapest N whose errors of e and t_c, averaged over the pairs
        // of a 20 % polydisperse bed and over contact onset phases, are within
        // 0.5 % (validate_collisions, "polydisperse pairs": e 0.33 %, t_c
        // 0.50 %; N = 25: 0.24 %, 0.38 %); q_sat of the water run is within its
        // batch-means error of N = 100 from N = 10 on
        // (validate_work_precision_transport). The DEM engine's own default
        // (dem::default_steps_per_contact = 50, the peer scene) is unchanged.
        integer("steps_per_contact", "-", "20", 5, 10000,
                "DEM steps per binary contact time of two mean grains (20: cheapest N with e and t_c within 0.5 % "
                "on average over a 20 % polydisperse bed; see validate_collisions)"),
    };
    for (auto& k : ct.keys)  // (the alternative forms of the law's parameters, cross_checks)
      k.form_key = k.name == "k" || k.name == "gamma" || k.name == "restitution" || k.name == "contact_time" ||
                   k.name == "hertz_modulus" || k.name == "poisson";
    for (auto& k : ct.keys)  // (added with contact.law; at their defaults the run is the paper's linear law)
      k.hashed_at_default = !(k.name == "law" || k.name == "restitution" || k.name == "contact_time" ||
                              k.name == "hertz_modulus" || k.name == "poisson");
    v.push_back(ct);

    SectionSpec cp{"coupling", "DEM-RANS coupling schedule, feedback layers and fluid column (src/coupling).", false, {}, {}};
    cp.keys = {
        real("fluid_interval", "sqrt(d/g)", "0.1", 1e-4, 100.0, "time between column solves"),
        real("averaging_time", "sqrt(d/g)", "1.0", 1e-4, 1e4, "exponential-moving-average time of the grain feedback"),
        integer("sample_every", "-", "10", 1, 1e6, "DEM steps between feedback samples"),
        real("relaxation", "-", "1.0", 0.0, 1.0, "under-relaxation of u(z) between solves", true),
        choice("feedback_mode", "implicit_drag", {"implicit_drag", "prescribed_stress"},
               "implicit_drag: linearised drag inside the column solve (stable); prescribed_stress: tau_f = u*^2 - tau_p "
               "measured (explicit; unstable in the bed without strong relaxation)"),
        real("layer_dz", "d", "0.1", 0.01, 1.0, "thickness of the feedback/profile layers"),
        real("layer_height", "d", "60.0", 3.0, 1e5, "layers reach this height above the bed surface (air: several 100 d)"),
        real("start_depth", "d", "5.0", 1.0, 50.0, "start of the column below the bed surface (paper: 4-5 grains)"),
        real("dz_fraction", "-", "0.05", 1e-3, 0.5, "uniform mesh step / min(lambda_b, nu/u*)"),
        flag("viscous_mesh", true,
             "true: the paper's uniform step dz_fraction min(lambda_b, nu/u*); false: dz_fraction lambda_b (a rough "
             "bed at Re* >> 1, where nu/u* is far below the grain and penetration scales; a coarser, cheaper column; "
             "keep dz_fraction <= 0.02 there: the step must resolve the pores' Brinkman length sqrt(nu d/(C_d |u|)))"),
        real("growth", "-", "1.03", 1.0, 1.5, "exponential mesh ratio above the bed"),
        real("z_top", "d", "1e4", 100.0, 1e8, "top of the column above the bed"),
        real("cd_inf", "-", "0.5", 0.0, kInf, "turbulent-limit drag coefficient of CdofR", true),
        real("R_u_c", "-", "24.0", 0.0, kInf, "transitional particle Reynolds number of CdofR"),
        real("hindrance_exponent", "-", "0.0", 0.0, 10.0,
             "Richardson-Zaki hindrance, not in the paper: each grain's drag (and its feedback on the fluid) times "
             "(1 - phi)^(-n), phi the averaged volume fraction at its centre (Maurin et al. 2015 and Yade's expoRZ: "
             "3.1); 0: none"),
    };
    for (auto& k : cp.keys)  // (out of the scene hash at its default: there the run is the one without it)
      if (k.name == "hindrance_exponent" || k.name == "viscous_mesh") k.hashed_at_default = false;
    for (auto& k : closure_keys()) cp.keys.push_back(k);
    v.push_back(cp);

    // ---- fluid velocity fluctuations seen by the grains (not the paper's) ---
    SectionSpec fl{"fluctuations",
                   "Optional, not the paper's model: turbulent velocity fluctuations of the fluid seen by each grain, "
                   "added to the fluid velocity of its drag. langevin: an Ornstein-Uhlenbeck velocity per grain and "
                   "direction with sigma_i = c_i l |du/dz| and Lagrangian time T_L = c_t / |du/dz| from the column's "
                   "mixing length and shear (models/turbulent_fluctuations.hpp, coupling/fluctuations.hpp). Without "
                   "this section, or with model = \"none\", the run is the paper's, to the bit.",
                   false, {}, {}};
    {
      KeySpec rs;
      rs.name = "reynolds_stress";
      rs.type = KeyType::Boolean;
      rs.unit = "-";
      rs.default_value = "true";
      rs.doc = "correlate u'_x with u'_z (rho = -1/(c_u c_w)) so that <u'w'> = -(l du/dz)^2, the column's Reynolds stress";
      fl.keys = {
          choice("model", "none", {"none", "langevin"}, "none: no fluctuations (the paper); langevin: the OU model"),
          integer("seed", "-", "1", 0, 9.0e15,
                  "seed of the counter-based Gaussian increments (the same run for any thread count)"),
          real("c_u", "-", "2.3", 0.0, 10.0,
               "streamwise intensity sigma_u / (l |du/dz|) (Nezu & Nakagawa 1993, log region: 2.30)"),
          real("c_v", "-", "1.63", 0.0, 10.0, "spanwise intensity sigma_v / (l |du/dz|) (Nezu & Nakagawa 1993: 1.63)"),
          real("c_w", "-", "1.27", 0.0, 10.0, "vertical intensity sigma_w / (l |du/dz|) (Nezu & Nakagawa 1993: 1.27)"),
          automatic(real("c_t", "-", "-1.0", 0.0, 100.0,
                         "Lagrangian time T_L |du/dz|; -1: 1/c_w^2, so that sigma_w^2 T_L is the eddy viscosity "
                         "l^2 |du/dz| (turbulent Schmidt number 1)",
                         true)),
          rs,
      };
      // at its default a key leaves the run as it is without the section (the
      // paper's): out of the scene hash, so [fluctuations] model = "none"
      // resumes the checkpoints of a scene without it
      for (auto& k : fl.keys) k.hashed_at_default = false;
    }
    v.push_back(fl);

    SectionSpec solver{"solver", "ODE integration of the fluid column (GSL gsl_odeiv2).", false, {}, {}};
    solver.keys = {
        choice("stepper", "rkck", {"rk8pd", "rkf45", "rkck", "rk4imp", "rk2imp", "bsimp", "msbdf"},
               "GSL stepper: explicit adaptive (rk8pd, rkf45, rkck) or implicit with Jacobian (rk4imp, rk2imp, bsimp, msbdf)"),
        real("rel_tol", "-", "1e-8", 1e-14, 0.1, "relative error tolerance per step"),
        real("abs_tol", "-", "1e-12", 0.0, 0.1, "absolute error tolerance per step", true),
        real("dz_fraction", "-", "0.05", 1e-4, 0.5,
             "mesh step as a fraction of min(lambda_b, nu/u*); above 0.5 the grid cannot resolve the penetration or viscous length"),
    };
    v.push_back(solver);

    SectionSpec out{"output", "What a run writes beside summary.json.", false, {}, {}};
    out.keys = {
        real("profile_points", "-", "400", 10, 1e6, "number of rows in the profile table (log-spaced where the column is)"),
    };
    v.push_back(out);
    return v;
  }();
  return specs;
}

namespace {

// The [inflow] section against its transport scene (inflow_run.hpp): its
// lengths inside the box, and the transport keys and sections this kind does
// not use, refused rather than ignored; every problem at once.
void inflow_checks(const Scene& s, std::vector<Problem>& p) {
  const auto& in = s.sections.at("inflow");
  const auto& tr = s.sections.at("transport");
  const auto& g = s.sections.at("grains");
  const double L = g.at("length").real;
  const std::string box = " on grains.length = " + core::format_double(L) + " d";
  auto add = [&](const std::map<std::string, Value>& sec, const std::string& section, const char* key,
                 const std::string& msg) {
    const auto& v = sec.at(key);
    p.push_back({v.origin, section + "." + key, v.literal(), msg});
  };
  const double width = in.at("width").real, catch_length = in.at("catch_length").real;
  if (!(width < 0.5 * L)) add(in, "inflow", "width", "must be below half the box" + box + ": lower width or raise grains.length");
  if (!(in.at("x0").real < L)) add(in, "inflow", "x0", "lies outside the box" + box);
  if (!(catch_length < 0.25 * L)) add(in, "inflow", "catch_length", "must be below a quarter of the box" + box);
  if (in.at("feed").boolean && !(in.at("feed_segment").real <= 0.25 * L))
    add(in, "inflow", "feed_segment", "must be at most a quarter of the box" + box);
  const double span = L - width - catch_length;
  if (!(span >= in.at("bin").real))
    add(in, "inflow", "bin",
        "exceeds the growth region (" + core::format_double(span) + " d = grains.length - inflow.width - inflow.catch_length)");
  if (!(span >= in.at("level_segment").real))
    add(in, "inflow", "level_segment", "exceeds the growth region (" + core::format_double(span) + " d)");
  const double fs = in.at("fluid_segment").real;
  if (fs > 0.0 && !(fs <= L)) add(in, "inflow", "fluid_segment", "exceeds the box" + box + " (0: one horizontally averaged column)");
  if (tr.at("target_rel_error").real > 0)
    add(tr, "transport", "target_rel_error", "not for an [inflow] run (it averages q(x) over transport.duration)");
  if (!tr.at("start_from").str.empty())
    add(tr, "transport", "start_from", "not for an [inflow] run (its bed starts at rest)");
  // (transport.checkpoint_interval is not read: this kind writes no checkpoint)
  if (tr.at("end_checkpoint").boolean)
    add(tr, "transport", "end_checkpoint",
        "an [inflow] run writes no checkpoint (the strip, sink and feeder are not in it): remove transport.end_checkpoint");
  if (tr.at("vtk_interval").real > 0) add(tr, "transport", "vtk_interval", "not written by an [inflow] run");
  if (s.has("channel"))
    p.push_back({s.source, "[channel]", "", "[inflow] and [channel] together are not supported (the strip's still "
                                            "fluid is a band of the boundary-layer column)"});
  if (g.at("bed").str == "rigid")
    add(g, "grains", "bed", "a rigid bed with [inflow]: the bed feeder and the sink act on an erodible bed");
}

}  // namespace

std::vector<Problem> cross_checks(const Scene& s) {
  std::vector<Problem> p;
  if (s.has("inflow") && s.has("transport")) inflow_checks(s, p);
  if (s.has("static_bed")) {
    const auto& sec = s.sections.at("static_bed");
    if (sec.at("profile").str == "file") {
      const auto& f = sec.at("profile_file");
      if (f.str.empty())
        p.push_back({f.origin, "static_bed.profile_file", "\"\"", "profile = \"file\" needs a profile_file (two columns z [d], phi)"});
      else if (!std::filesystem::exists(f.str))
        p.push_back({f.origin, "static_bed.profile_file", f.literal(), "file not found; give a path relative to where sedrans runs"});
    }
  }
  if (s.has("contact")) {
    // one form of the contact parameters: k and gamma, or the targets
    // restitution and contact_time (linear); E*, nu, restitution (hertz_mindlin)
    const auto& c = s.sections.at("contact");
    auto given = [&](const char* k) { return c.count(k) && c.at(k).origin != "default"; };
    const bool hertz = c.at("law").str == "hertz_mindlin";
    const bool targets = given("restitution") || given("contact_time");
    for (const char* k : {"k", "gamma"})
      if (given(k) && (hertz || targets))
        p.push_back({c.at(k).origin, std::string("contact.") + k, c.at(k).literal(),
                     hertz ? "contact.law = \"hertz_mindlin\" has no k or gamma; remove it (the law takes "
                             "hertz_modulus, poisson, restitution)"
                           : "give either k and gamma or the targets restitution and contact_time, not both; "
                             "remove k and gamma or the targets"});
    if (hertz && given("contact_time"))
      p.push_back({c.at("contact_time").origin, "contact.contact_time", c.at("contact_time").literal(),
                   "the Hertz contact time depends on the impact speed; set hertz_modulus instead"});
    if (!hertz)
      for (const char* k : {"hertz_modulus", "poisson"})
        if (given(k))
          p.push_back({c.at(k).origin, std::string("contact.") + k, c.at(k).literal(),
                       "only for contact.law = \"hertz_mindlin\"; remove it or set law = \"hertz_mindlin\""});
    // the contact time of two mean grains (m_eff = 1/2) sets dt
    // (dem::bed_system): an over-damped law has none
    const double k = c.at("k").real, gamma = c.at("gamma").real;
    if (!hertz && !targets && !(gamma < 2.0 * std::sqrt(0.5 * k)))
      p.push_back({c.at("gamma").origin, "contact.gamma", c.at("gamma").literal(),
                   "over-damped with contact.k = " + c.at("k").literal() + ": two mean grains have no contact time "
                   "(need contact.gamma < 2 sqrt(contact.k / 2) = " + core::format_double(2.0 * std::sqrt(0.5 * k)) +
                   "); lower contact.gamma or raise contact.k"});
  }
  if (s.has("transport") && s.has("grains")) {
    const auto& g = s.sections.at("grains");
    if (g.at("layout").str == "quasi_2d" && g.at("width").real != 1.0)
      p.push_back({g.at("width").origin, "grains.width", g.at("width").literal(),
                   "a quasi-2D box is 1 d thick (paper: L x 1 d x H); remove width or use layout = \"periodic_3d\""});
    if (g.at("bed").str != "rigid" && g.at("stock").integer != 0)
      p.push_back({g.at("stock").origin, "grains.stock", g.at("stock").literal(),
                   "a stock of mobile grains is only for a rigid bed: set grains.bed = \"rigid\" or remove stock "
                   "(an erodible bed's mobile grains are grains.count)"});
    // The stock amplifies the growing mode that the shooting of
    // coupling::CoupledColumn crosses above its matching height: the
    // round-off floor of tau_top - 1 at adjacent doubles of the shooting
    // parameter grows ~7-fold a layer (L = 100 d, Theta = 0.015, seed 1: at
    // most 4.7e-4 with stock 200, 1.2e-3 with 300, 8e-3 with 400, against the
    // 1e-3 the column accepts there), so three layers stop the run. Two layers
    // run at Theta = 0.025 and 0.04, and at 0.015 for two seeds of four (the
    // other two reach 1.1e-3 and 1.6e-2). A layer holds ~ L W grains.
    if (g.at("bed").str == "rigid") {
      const double w = g.at("layout").str == "periodic_3d" ? g.at("width").real : 1.0;
      const double max_stock = std::floor(2.0 * g.at("length").real * w);
      if (static_cast<double>(g.at("stock").integer) > max_stock)
        p.push_back({g.at("stock").origin, "grains.stock", g.at("stock").literal(),
                     "more than two layers of mobile grains on the rigid bed (at most 2 length width / d^2 = " +
                         core::format_double(max_stock) + " grains here): under a thicker stock the fluid column's "
                         "shooting cannot reach its tolerance in double precision; lower grains.stock or raise "
                         "grains.length"});
    }
  }
  return p;
}

}  // namespace sedrans::scene
