#pragma once
// Private helpers of the verification harness: the shared signal analysis (slosh/pipeline/analysis.hpp,
// probes.hpp) under the names the cases use, SPH configuration as JSON (for task hashing), small utilities.
#include <string>

#include <nlohmann/json.hpp>

#include "slosh/pipeline/analysis.hpp"
#include "slosh/pipeline/probes.hpp"
#include "slosh/pipeline/verify.hpp"
#include "slosh/solver/simulation.hpp"

namespace slosh::pipeline::verify {

using analysis::antisymmetric;
using analysis::DecayFit;
using analysis::estimate_damping;
using analysis::finite_or_null;
using analysis::fit_damped_sinusoid;
using analysis::fit_energy_decay;
using analysis::fit_free_decay;
using analysis::fit_power_law;
using analysis::fit_released_tilt;
using analysis::glob_match;
using analysis::interp;
using analysis::max_abs;
using analysis::pearson;
using analysis::PowerFit;
using analysis::slice;

/// A row's own fields as JSON (quantity, measured and expected (null when not finite), tolerance, check,
/// units, source, note): the case tasks' outputs and verify.json's rows (which add case and status).
nlohmann::json row_fields(const Row& r);
/// The inverse of row_fields (case id and status left to the caller); InputError on an unknown check.
Row row_from_fields(const nlohmann::json& j);

/// Every field of the config that changes a run's result (for the DAG's input hash and the report).
nlohmann::json sim_config_json(const solver::SimulationConfig& c);

/// The n-th zero of J1'(x) by bisection (std::cyl_bessel_j; independent of analytic/'s GSL root finder).
double j1p_zero(int n);

/// "0.05" -> "0p05" (for ids).
std::string id_number(double v);

}  // namespace slosh::pipeline::verify
