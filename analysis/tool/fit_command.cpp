#include "command_registry.hpp"

#include "splitbottom/band/band_analysis.hpp"
#include "splitbottom/io/profile_io.hpp"
#include "splitbottom/reports/band_report.hpp"
#include "splitbottom/reports/fields_report.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

namespace sbtool {
namespace {

struct FitArgs {
  std::string profile;
  std::string H;           // a height in m, or "auto": take it from fields_json
  std::string fields_json; // written by `sbtool fields --json`
  std::string Rs;          // a radius in m, or "auto": the cell's, from fields_json
  // the base z0 of the flow: "auto" (fields_json's glued bottom layer), "floor" (0) or a height in
  // m; "" : auto with fields_json, floor without
  std::string base;
  double zmin_over_H = 0.1;
  double zmax_over_H = 1.0;
  bool absolute_sigma = false;
  std::size_t bootstrap = 0; // resamples; 0: none
  std::size_t block = 3;
  std::string csv_out;
  std::string json_out;
};

std::ofstream open_output(const std::string &path)
{
  std::ofstream out(path);
  if (!out) throw std::runtime_error(fmt::format("{}: cannot open for writing", path));
  return out;
}

// --H as a number, or with --H auto the filling height in the fields JSON.
double filling_height(const FitArgs &args)
{
  if (args.H != "auto") {
    if (!args.fields_json.empty() && args.Rs != "auto")
      throw std::runtime_error("--fields is only read with --H auto or --Rs auto");
    return std::stod(args.H); // validated as a positive number by the option
  }
  if (args.fields_json.empty())
    throw std::runtime_error("--H auto needs --fields FIELDS.json (from `sbtool fields --json`)");
  const auto h = splitbottom::read_filling_height_json(args.fields_json);
  if (!h.ok())
    throw std::runtime_error(fmt::format("{}: no filling height to use for --H auto ({}: {})",
                                         args.fields_json, splitbottom::to_string(h.status),
                                         h.reason));
  return h.H_m;
}

// --Rs as a number, or with --Rs auto the split radius of the cell in the fields JSON.
double split_radius(const FitArgs &args)
{
  if (args.Rs != "auto") return std::stod(args.Rs); // validated as a positive number
  if (args.fields_json.empty())
    throw std::runtime_error("--Rs auto needs --fields FIELDS.json (from `sbtool fields --run`)");
  std::ifstream in(args.fields_json);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open", args.fields_json));
  const auto j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.contains("cell") || !j["cell"].contains("split_radius_m") ||
      !j["cell"]["split_radius_m"].is_number())
    throw std::runtime_error(fmt::format("{}: no cell.split_radius_m for --Rs auto (written by "
                                         "`sbtool fields --run` for a finished run)",
                                         args.fields_json));
  return j["cell"]["split_radius_m"].get<double>();
}

// The base of the flow: --base as a height, the floor, or the glued bottom layer of fields.json.
std::pair<double, std::string> base_height(const FitArgs &args)
{
  const std::string &base = args.base.empty() ? "auto" : args.base;
  if (base == "floor" || (args.base.empty() && args.fields_json.empty())) return {0.0, "the floor"};
  if (base != "auto") return {std::stod(base), "--base"}; // validated as a number >= 0
  if (args.fields_json.empty())
    throw std::runtime_error("--base auto needs --fields FIELDS.json (from `sbtool fields --run`)");
  std::ifstream in(args.fields_json);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open", args.fields_json));
  const auto j = nlohmann::json::parse(in, nullptr, false);
  const bool has_base = !j.is_discarded() && j.contains("base") && j["base"].contains("height_m") &&
                        j["base"]["height_m"].is_number();
  if (!has_base && args.base.empty())
    return {0.0, fmt::format("the floor: {} has no glued bottom layer", args.fields_json)};
  if (!has_base)
    throw std::runtime_error(fmt::format("{}: no base.height_m for --base auto (written by "
                                         "`sbtool fields --run` for a run with particle "
                                         "snapshots); --base floor measures z from the floor",
                                         args.fields_json));
  return {j["base"]["height_m"].get<double>(),
          fmt::format("the top of the glued bottom layer, from {}", args.fields_json)};
}

CLI::App *add_fit_command(CLI::App &app, FitArgs &args)
{
  auto *cmd = app.add_subcommand(
      "fit", "Fit the erf profile per height, then Unger's law (beta) and Ries' law (Wtop, gamma)");
  cmd->add_option("--profile", args.profile, "Profile CSV with columns r, z, omega, sigma")
      ->required();
  const CLI::Validator height_value(
      [](std::string &text) -> std::string {
        if (text == "auto") return {};
        return CLI::PositiveNumber(text);
      },
      "POSITIVE|auto");
  cmd->add_option(
         "--H", args.H,
         "Filling height [m], or 'auto' for the one `sbtool fields` found (needs --fields)")
      ->required()
      ->check(height_value);
  cmd->add_option("--fields", args.fields_json,
                  "Fields JSON written by `sbtool fields --json`, the source of --H auto and "
                  "--Rs auto");
  cmd->add_option("--Rs", args.Rs, "Split radius [m], or 'auto' for the run's (needs --fields)")
      ->required()
      ->check(height_value);
  cmd->add_option("--base", args.base,
                  "Base z0 of the flow, where z/H starts: 'auto' (the top of the glued bottom "
                  "layer, from --fields; the default with --fields), 'floor' (the default "
                  "without) or a height [m]")
      ->check(CLI::Validator(
          [](std::string &text) -> std::string {
            if (text == "auto" || text == "floor") return {};
            return CLI::NonNegativeNumber(text);
          },
          "auto|floor|HEIGHT"));
  cmd->add_option("--zmin", args.zmin_over_H, "Lowest z/H fitted")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--zmax", args.zmax_over_H, "Highest z/H fitted")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_flag("--absolute-sigma", args.absolute_sigma,
                "Treat sigma as true standard errors (default: relative weights, errors scaled "
                "by chi2/dof)");
  cmd->add_option("--bootstrap", args.bootstrap,
                  "Also block-bootstrap the Unger and Ries fits with this many resamples "
                  "(neighbouring heights are correlated; 0: no)")
      ->capture_default_str();
  cmd->add_option("--block", args.block, "Rows per bootstrap block")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{1}, std::size_t{100}));
  cmd->add_option("--csv", args.csv_out, "Write the per-row fits as CSV");
  cmd->add_option("--json", args.json_out, "Write all fits as JSON");
  return cmd;
}

int run_fit(const FitArgs &args)
{
  const double H_m = filling_height(args);
  const auto profile = splitbottom::read_profile_csv(args.profile);

  splitbottom::BandAnalysisOptions options;
  options.H_m = H_m;
  options.Rs_m = split_radius(args);
  const auto [z0, base_source] = base_height(args);
  options.base_height_m = z0;
  options.zmin_over_H = args.zmin_over_H;
  options.zmax_over_H = args.zmax_over_H;
  options.bootstrap_resamples = args.bootstrap;
  options.bootstrap_block = args.block;
  const auto scale =
      args.absolute_sigma ? splitbottom::SigmaScale::absolute : splitbottom::SigmaScale::relative;
  options.erf.sigma_scale = options.unger.sigma_scale = options.ries.sigma_scale = scale;
  const auto analysis = splitbottom::analyse_band(profile, options);

  fmt::print("profile: {} ({} samples)\n", args.profile, profile.size());
  if (args.H == "auto") fmt::print("H = {} m (from {})\n", H_m, args.fields_json);
  if (args.Rs == "auto") fmt::print("Rs = {} m (from {})\n", options.Rs_m, args.fields_json);
  fmt::print("base z0 = {} m ({})\n", z0, base_source);
  fmt::print("{}", splitbottom::band_analysis_summary(analysis));

  if (!args.csv_out.empty()) {
    auto out = open_output(args.csv_out);
    splitbottom::write_band_rows_csv(out, analysis);
  }
  if (!args.json_out.empty()) {
    auto out = open_output(args.json_out);
    out << splitbottom::band_analysis_json(analysis) << '\n';
  }

  if (!analysis.ok()) {
    fmt::print(stderr, "sbtool fit: fit failed:{}{}\n",
               analysis.unger.ok() ? "" : " Unger (" + analysis.unger.reason + ")",
               analysis.ries.ok() ? "" : " Ries (" + analysis.ries.reason + ")");
    return exit_fit_failed;
  }
  return exit_ok;
}

const CommandRegistrar registrar{"fit", add_fit_command, run_fit};

} // namespace

} // namespace sbtool
