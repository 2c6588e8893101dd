#include "tuning/report/report.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <deque>
#include <utility>
#include <vector>

#include "sim/base/config_dir.h"
#include "sim/base/csv_table.h"
#include "sim/base/gnuplot.h"
#include "sim/base/input_error.h"
#include "sim/base/staged_dir.h"
#include "sim/base/tool_main.h"
#include "sim/normalised_state.h"
#include "sim/vehicle_config.h"

namespace hydestoc {
namespace {

namespace fs = std::filesystem;

std::string html_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

struct Campaign {
  fs::path dir;
  std::string label;
  std::vector<double> miss_m, td_speed_mps;  ///< of the episodes at rest
  std::vector<fs::path> trajectories;
  // For the side-by-side table: from episodes.csv ...
  std::string rule, scenario;
  std::size_t episodes = 0, landed = 0;
  double fuel_landed_kg = 0.0;  ///< summed over the landings (outcome landed)
  // ... and from campaign.json, where the campaign has one (the DDS clock's
  // before this version have none).
  std::string seed = "-", command = "-", config_digest = "-", version = "-";
};

Campaign load_campaign(const fs::path& dir) {
  Campaign c;
  c.dir = dir;
  c.label = dir.filename().string();
  const fs::path file = dir / "episodes.csv";
  const CsvTable csv = read_csv_table(file);
  const std::size_t outcome = csv.at("outcome"), miss = csv.at("miss_m"), td_vy = csv.at("td_vy"),
                    rule = csv.at("rule"), scenario = csv.at("scenario"), fuel = csv.at("fuel_kg");
  if (!csv.rows.empty()) {
    c.rule = csv.rows.front()[rule];
    c.scenario = csv.rows.front()[scenario];
    c.label = fmt::format("{} ({})", c.label, c.rule);
  }
  c.episodes = csv.rows.size();
  for (const auto& row : csv.rows) {
    if (row[outcome] == "landed" || row[outcome] == "landed_off_pad") {
      c.miss_m.push_back(csv.number(row[miss]));
      c.td_speed_mps.push_back(std::abs(csv.number(row[td_vy])));
    }
    if (row[outcome] == "landed") {
      ++c.landed;
      c.fuel_landed_kg += csv.number(row[fuel]);
    }
  }
  if (fs::exists(dir / "campaign.json")) {
    const nlohmann::json j =
        nlohmann::json::parse(read_file(dir / "campaign.json"), nullptr, false);
    if (j.is_discarded() || !j.is_object())
      throw InputError(fmt::format("{}: expected a JSON object", (dir / "campaign.json").string()));
    const auto text = [&j](const char* key) {
      return j.contains(key) ? (j[key].is_string() ? j[key].get<std::string>() : j[key].dump())
                             : std::string("-");
    };
    c.seed = text("seed");
    c.command = text("command");
    c.config_digest = text("config_digest");
    c.version = text("version");
  }
  if (fs::is_directory(dir / "trajectories")) {
    for (const auto& entry : fs::directory_iterator(dir / "trajectories"))
      c.trajectories.push_back(entry.path());
    std::sort(c.trajectories.begin(), c.trajectories.end());
  }
  return c;
}

/// gnuplot's single-quoted string (labels come from folder names).
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s)
    out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

/// The opening of a gnuplot script that draws one PNG figure.
std::string png_figure(const std::string& size, const std::string& output, const std::string& title,
                       const std::string& xlabel, const std::string& ylabel) {
  return fmt::format(R"gp(set terminal pngcairo size {} font "sans,10"
set termoption noenhanced
set output "{}"
set title "{}"
set xlabel "{}"
set ylabel "{}"
set grid
)gp",
                     size, output, title, xlabel, ylabel);
}

/// Silverman's rule of thumb, 1.06 sigma n^(-1/5), stated on the plot
/// rather than left to gnuplot's own choice (a floor for equal values).
double silverman_bandwidth(const std::vector<double>& values) {
  const double n = static_cast<double>(values.size());
  double mean = 0.0, square = 0.0;
  for (double v : values)
    mean += v / n;
  for (double v : values)
    square += (v - mean) * (v - mean) / (n - 1.0);
  return std::max(1.06 * std::sqrt(square) * std::pow(n, -0.2), 1e-6);
}

/// Density (kernel) and box plots of one quantity per campaign.
std::string distribution_script(const std::vector<Campaign>& campaigns, const std::string& name,
                                const std::string& axis) {
  std::string density, box, xtics, cdf;
  int k = 0;
  for (std::size_t i = 0; i < campaigns.size(); ++i) {
    const auto& values = name == "miss" ? campaigns[i].miss_m : campaigns[i].td_speed_mps;
    if (values.size() < 2)
      continue;
    const std::string dat = fmt::format("{}_{}.dat", name, i);
    const double bandwidth = silverman_bandwidth(values);
    density +=
        fmt::format("{}\"{}\" using 1:2 smooth kdensity bandwidth {} with lines lw 2 title {}",
                    density.empty() ? "" : ", \\\n  ", dat, bandwidth,
                    quoted(fmt::format("{} (n = {}, bandwidth {:.3g})", campaigns[i].label,
                                       values.size(), bandwidth)));
    cdf += fmt::format("{}\"{}\" using 1:2 smooth cumulative with steps lw 2 title {}",
                       cdf.empty() ? "" : ", \\\n  ", dat,
                       quoted(fmt::format("{} (n = {})", campaigns[i].label, values.size())));
    ++k;
    box += fmt::format("{}\"{}\" using ({}):1 with boxplot notitle", box.empty() ? "" : ", \\\n  ",
                       dat, k);
    xtics += fmt::format("{}{} {}", xtics.empty() ? "" : ", ", quoted(campaigns[i].label), k);
  }
  if (k == 0)
    return {};
  return png_figure("900,420", name + "_density.png", axis + ": density over the episodes at rest",
                    axis, "density") +
         fmt::format(R"gp(plot {2}
set output "{0}_box.png"
set title "{1}: box plot over the episodes at rest"
set xlabel ""
set ylabel "{1}"
set style fill solid 0.3
set xtics ({3})
set xrange [0.5:{4}.5]
plot {5}
set output "{0}_cdf.png"
set title "{1}: share of the episodes at rest at or below"
set xlabel "{1}"
set ylabel "share"
set style fill empty
set xtics autofreq
set autoscale x
set yrange [0:1]
plot {6}
)gp",
                     name, axis, density, xtics, k, box, cdf);
}

/// Every touchdown at rest of every campaign: the miss against |vy|, with
/// the pad's edge and the legs' limit.
std::string touchdown_script(const std::vector<Campaign>& campaigns, double pad_half_length_m,
                             double max_vy_mps) {
  std::string plot;
  for (std::size_t i = 0; i < campaigns.size(); ++i) {
    if (campaigns[i].miss_m.empty())
      continue;
    plot += fmt::format(
        "{}\"touchdown_{}.dat\" using 1:2 with points pt 7 ps 0.6 title {}",
        plot.empty() ? "" : ", \\\n  ", i,
        quoted(fmt::format("{} (n = {})", campaigns[i].label, campaigns[i].miss_m.size())));
  }
  if (plot.empty())
    return {};
  return png_figure("900,500", "touchdown_scatter.png", "touchdowns of the episodes at rest",
                    "miss distance (m)", "|td_vy| (m/s)") +
         fmt::format(R"gp(set yrange [0:1.1*{1}]
set xrange [0:*]
$edge << EOD
{2} 0
{2} {1}
EOD
plot {0}, \
  {1} with lines dt 2 lc rgb "red" title "legs' limit", \
  $edge with lines dt 3 lc rgb "red" title "pad's edge"
)gp",
                     plot, max_vy_mps, pad_half_length_m);
}

/// What the trajectory panels draw beside the flight: the vehicle's pad and
/// limits.
struct Limits {
  double pad_half_length_m, max_touchdown_vy_mps, tilt_limit_deg;
};

std::string trajectory_script(const std::string& stem, const std::string& title,
                              const Limits& limits, bool touched_down) {
  const std::string touchdown =
      touched_down
          ? fmt::format(
                R"gp("{}_touchdown.dat" using 1:2 with points pt 7 ps 1.5 title "first foot contact", \
  )gp",
                stem)
          : std::string();
  return fmt::format(R"gp(set terminal pngcairo size 1100,900 font "sans,9"
set termoption noenhanced
set output "{0}.png"
set multiplot layout 3,2 title {1}
set grid
set xlabel "x (m), equal scale"
set ylabel "height of the body bottom (m)"
set size ratio -1
set xrange [-{2}-1:{2}+1]
set key below
set arrow 1 from -{2},0 to {2},0 nohead lw 4 lc rgb "#555555"
plot "{0}.dat" using 2:3 with lines lw 2 title "path", \
  {5}NaN with lines lw 4 lc rgb "#555555" title "pad"
unset arrow 1
set size noratio
set autoscale x
set key inside bottom right
set xlabel "t (s)"
set ylabel "vy (m/s)"
plot "{0}.dat" using 1:4 with lines lw 2 notitle, -{3} with lines dt 2 lc rgb "red" title "legs' limit"
set ylabel "tilt (deg)"
plot "{0}.dat" using 1:5 with lines lw 2 notitle, {4} with lines dt 2 lc rgb "red" title "tilt limit", \
  -{4} with lines dt 2 lc rgb "red" notitle
set ylabel "propellant (kg)"
plot "{0}.dat" using 1:6 with lines lw 2 notitle
set ylabel "main engine Fe"
plot "{0}.dat" using 1:7 with steps lw 1 lc rgb "#bbbbbb" title "per step", \
  "{0}.dat" using 1:9 with lines lw 2 lc rgb "#1f5fbf" title "mean over 0.25 s"
set ylabel "Lyapunov V = s's"
set logscale y
plot "{0}.dat" using 1:8 with lines lw 2 notitle
unset multiplot
)gp",
                     stem, quoted(title), limits.pad_half_length_m, limits.max_touchdown_vy_mps,
                     limits.tilt_limit_deg, touchdown);
}

/// The flight of a trajectory: t, x, y, vy, tilt, propellant, fe, V and
/// Fe's mean over the last 0.25 s per step until the first foot contact;
/// fills the figures and `touchdown` (x, y at the first contact, if any).
std::string trajectory_data(const fs::path& file, TrajectoryFigures& f,
                            std::string* touchdown = nullptr) {
  const CsvTable csv = read_csv_table(file);
  const std::size_t t = csv.at("t_s"), x = csv.at("x_m"), y = csv.at("y_m"), vx = csv.at("vx_mps"),
                    vy = csv.at("vy_mps"), th = csv.at("theta_deg"), om = csv.at("omega_dps"),
                    prop = csv.at("propellant_kg"), fe = csv.at("fe"), left = csv.at("foot_left"),
                    right = csv.at("foot_right");
  std::string dat;
  double previous_v = NAN, previous_fe = NAN, variation = 0.0, t0 = NAN, t1 = 0.0;
  std::size_t steps = 0, decreasing = 0;
  std::deque<std::pair<double, double>> engine_window;  // (t, fe) of the last 0.25 s
  double engine_sum = 0.0;
  for (const auto& row : csv.rows) {
    if (row[left] == "1" || row[right] == "1") {
      if (touchdown != nullptr)
        *touchdown = fmt::format("{} {}\n", row[x], row[y]);
      break;
    }
    Measurement m;
    m.x_m = csv.number(row[x]);
    m.y_m = csv.number(row[y]);
    m.vx_mps = csv.number(row[vx]);
    m.vy_mps = csv.number(row[vy]);
    m.theta_rad = csv.number(row[th]) * M_PI / 180.0;
    m.omega_radps = csv.number(row[om]) * M_PI / 180.0;
    const NormalisedState s = normalise(m);
    const double v = s.dx * s.dx + s.dy * s.dy + s.vx * s.vx + s.vy * s.vy + s.theta * s.theta +
                     s.omega * s.omega;
    const double time = csv.number(row[t]), engine = std::max(0.0, csv.number(row[fe]));
    if (std::isnan(t0)) {
      t0 = time;
      f.lyapunov_start = v;
    } else {
      ++steps;
      decreasing += v < previous_v ? 1 : 0;
      variation += std::abs(engine - previous_fe);
    }
    f.lyapunov_end = v;
    previous_v = v;
    previous_fe = engine;
    t1 = time;
    engine_window.emplace_back(time, engine);
    engine_sum += engine;
    while (engine_window.front().first <= time - 0.25) {
      engine_sum -= engine_window.front().second;
      engine_window.pop_front();
    }
    dat += fmt::format("{} {} {} {} {} {} {} {} {}\n", time, m.x_m, m.y_m, m.vy_mps, row[th],
                       row[prop], engine, v, engine_sum / double(engine_window.size()));
  }
  f.lyapunov_decreasing_share = steps > 0 ? double(decreasing) / double(steps) : 0.0;
  f.chattering_per_s = t1 > t0 ? variation / (t1 - t0) : 0.0;
  return dat;
}

void write_values(const fs::path& file, const std::vector<double>& values) {
  std::string dat;
  for (double v : values)
    dat += fmt::format("{} {}\n", v, 1.0 / double(values.size()));  // kdensity weights
  write_file_atomically(file, dat);
}

}  // namespace

std::vector<fs::path> find_campaigns(const std::vector<fs::path>& paths) {
  std::vector<fs::path> found;
  for (const fs::path& p : paths) {
    if (fs::exists(p / "episodes.csv")) {
      found.push_back(p);
      continue;
    }
    if (!fs::is_directory(p))
      throw InputError(fmt::format("{}: not a folder", p.string()));
    std::vector<fs::path> inside;
    for (const auto& entry : fs::directory_iterator(p)) {
      if (fs::exists(entry.path() / "episodes.csv"))
        inside.push_back(entry.path());
    }
    if (inside.empty()) {
      throw InputError(fmt::format(
          "{}: expected a campaign folder (with episodes.csv) or a folder of them", p.string()));
    }
    std::sort(inside.begin(), inside.end());
    found.insert(found.end(), inside.begin(), inside.end());
  }
  return found;
}

TrajectoryFigures trajectory_figures(const fs::path& file) {
  TrajectoryFigures f;
  f.file = file.filename().string();
  trajectory_data(file, f);
  return f;
}

/// The campaigns side by side: what flew, on what, how well, and what made
/// it (seed, command, configuration digest, version).
std::string comparison_table(const std::vector<Campaign>& campaigns) {
  std::string html =
      "<h2>Side by side</h2>\n<table><tr><th>campaign</th><th>rule</th><th>scenario</th>"
      "<th>seed</th><th>landed</th><th>mean miss (m)</th><th>mean |td_vy| (m/s)</th>"
      "<th>mean fuel (kg)</th><th>configuration digest</th><th>version</th><th>command</th></tr>\n";
  const auto mean = [](const std::vector<double>& v) {
    double sum = 0.0;
    for (double x : v)
      sum += x;
    return v.empty() ? std::string("-") : fmt::format("{:.3f}", sum / double(v.size()));
  };
  for (const Campaign& c : campaigns) {
    html += fmt::format(
        "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{} of {}</td><td>{}</td><td>{}</td>"
        "<td>{}</td><td><code>{}</code></td><td>{}</td><td style=\"text-align:left\"><code>{}"
        "</code></td></tr>\n",
        html_escape(c.dir.filename().string()), html_escape(c.rule), html_escape(c.scenario),
        html_escape(c.seed), c.landed, c.episodes, mean(c.miss_m), mean(c.td_speed_mps),
        c.landed ? fmt::format("{:.3f}", c.fuel_landed_kg / double(c.landed)) : "-",
        html_escape(c.config_digest), html_escape(c.version), html_escape(c.command));
  }
  return html +
         "</table>\n<p>Miss and |td_vy| over the episodes at rest (on the pad or off "
         "it), fuel over the landings on the pad.</p>\n";
}

std::vector<TrajectoryFigures> write_report(const std::vector<fs::path>& paths, const fs::path& dir,
                                            bool replace, const std::string& made_by) {
  std::vector<Campaign> campaigns;
  for (const fs::path& p : paths)
    campaigns.push_back(load_campaign(p));
  const VehicleConfig vehicle = load_vehicle_config(shipped_config_dir() / "vehicle.yaml");
  const Limits limits{vehicle.pad_half_length_m, vehicle.max_touchdown_vy_mps,
                      vehicle.tilt_limit_rad * 180.0 / M_PI};
  StagedDir out(dir, replace);
  std::string html = R"(<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>hydestoc report</title>
<style>body{font-family:sans-serif;margin:2em;max-width:1200px} pre{background:#f4f4f4;padding:1em;overflow:auto}
table{border-collapse:collapse} td,th{border:1px solid #bbb;padding:4px 8px;text-align:right} img{max-width:100%}</style>
</head><body><h1>hydestoc report</h1>
)";
  html += fmt::format("<p>Made by <code>{}</code>, hydestoc {}.</p>\n", html_escape(made_by),
                      html_escape(hydestoc_version()));
  html += comparison_table(campaigns);
  html += "<h2>Summaries</h2>\n";
  for (const Campaign& c : campaigns) {
    html += fmt::format("<h3>{}</h3>\n<pre>{}</pre>\n", html_escape(c.label),
                        fs::exists(c.dir / "summary.txt")
                            ? html_escape(read_file(c.dir / "summary.txt"))
                            : "(no summary.txt)");
    html += fmt::format("<p>Configuration (<code>campaign.json</code>):</p>\n<pre>{}</pre>\n",
                        fs::exists(c.dir / "campaign.json")
                            ? html_escape(read_file(c.dir / "campaign.json"))
                            : "(no campaign.json)");
  }
  for (std::size_t i = 0; i < campaigns.size(); ++i) {
    write_values(out.path() / fmt::format("miss_{}.dat", i), campaigns[i].miss_m);
    write_values(out.path() / fmt::format("tdspeed_{}.dat", i), campaigns[i].td_speed_mps);
    std::string touchdowns;
    for (std::size_t e = 0; e < campaigns[i].miss_m.size(); ++e)
      touchdowns += fmt::format("{} {}\n", campaigns[i].miss_m[e], campaigns[i].td_speed_mps[e]);
    write_file_atomically(out.path() / fmt::format("touchdown_{}.dat", i), touchdowns);
  }
  html += "<h2>Miss distance and touchdown speed</h2>\n";
  for (const auto& [name, axis] :
       {std::pair{std::string("miss"), std::string("miss distance (m)")},
        std::pair{std::string("tdspeed"), std::string("touchdown speed |td_vy| (m/s)")}}) {
    const std::string script = distribution_script(campaigns, name, axis);
    if (script.empty()) {
      html += fmt::format("<p>{}: fewer than two episodes at rest in every campaign.</p>\n", axis);
      continue;
    }
    render_gnuplot(out.path() / (name + ".gp"), script);
    html += fmt::format(
        "<img src=\"{0}_density.png\" alt=\"{0} density\">\n"
        "<img src=\"{0}_box.png\" alt=\"{0} box plot\">\n"
        "<img src=\"{0}_cdf.png\" alt=\"{0} cumulative distribution\">\n",
        name);
  }
  if (const std::string script =
          touchdown_script(campaigns, limits.pad_half_length_m, limits.max_touchdown_vy_mps);
      !script.empty()) {
    render_gnuplot(out.path() / "touchdown.gp", script);
    html += "<img src=\"touchdown_scatter.png\" alt=\"touchdown scatter\">\n";
  }

  std::vector<TrajectoryFigures> figures;
  html += "<h2>Trajectories</h2>\n";
  std::string rows;
  for (std::size_t i = 0; i < campaigns.size(); ++i) {
    for (const fs::path& file : campaigns[i].trajectories) {
      TrajectoryFigures f;
      f.campaign = campaigns[i].label;
      f.file = file.filename().string();
      const std::string stem = fmt::format("trajectory_{}_{}", i, file.stem().string());
      std::string touchdown;
      write_file_atomically(out.path() / (stem + ".dat"), trajectory_data(file, f, &touchdown));
      if (!touchdown.empty())
        write_file_atomically(out.path() / (stem + "_touchdown.dat"), touchdown);
      render_gnuplot(
          out.path() / (stem + ".gp"),
          trajectory_script(stem, f.campaign + ": " + f.file, limits, !touchdown.empty()));
      html += fmt::format("<h3>{}: {}</h3>\n<img src=\"{}.png\" alt=\"{}\">\n",
                          html_escape(f.campaign), f.file, stem, stem);
      rows += fmt::format(
          "<tr><td>{}</td><td>{}</td><td>{:.4g}</td><td>{:.4g}</td><td>{:.0f} %</td><td>{}</td>"
          "<td>{:.3f}</td></tr>\n",
          html_escape(f.campaign), f.file, f.lyapunov_start, f.lyapunov_end,
          100.0 * f.lyapunov_decreasing_share, f.lyapunov_end < f.lyapunov_start ? "yes" : "no",
          f.chattering_per_s);
      figures.push_back(f);
    }
  }
  if (figures.empty()) {
    html +=
        "<p>No trajectories recorded: run the campaign with <code>--trajectories "
        "LIST</code> (hydestoc-mc) to draw chosen episodes.</p>\n";
  } else {
    html +=
        "<h3>Lyapunov function and chattering (over the flight, to the first foot "
        "contact)</h3>\n<table><tr><th>campaign</th><th>trajectory</th><th>V start</th>"
        "<th>V at touchdown</th><th>steps with V falling</th><th>V decreased</th>"
        "<th>Fe total variation per s</th></tr>\n" +
        rows + "</table>\n";
  }
  html += "</body></html>\n";
  write_file_atomically(out.path() / "index.html", html);
  out.commit();
  return figures;
}

}  // namespace hydestoc
