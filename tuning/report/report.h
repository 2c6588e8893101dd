#pragma once

// Campaign reports (hydestoc-report, launch/report.sh): one HTML page over
// one or more campaign folders (as hydestoc-mc / hydestoc-clock write
// them), with the summary tables and each campaign's configuration
// (campaign.json), density (n and Silverman's bandwidth stated), box and
// cumulative plots of miss distance and touchdown speed per campaign, the
// touchdowns' miss against |vy| with the pad's edge and the legs' limit,
// and for each
// recorded trajectory (--trajectories) the x-y path on an equal scale with
// the pad and the first foot contact, descent rate and tilt against the
// legs' and tilt limits (of the shipped vehicle.yaml), propellant, the
// main-engine command with its 0.25 s mean, the quadratic Lyapunov
// function V = s's of the normalised state along the descent, and the
// main-engine chattering (total variation of Fe per second of flight).
// Plots are PNG through gnuplot.

#include <filesystem>
#include <string>
#include <vector>

namespace hydestoc {

/// The campaign folders under `paths`: each path is a campaign folder (it
/// holds episodes.csv) or a folder of them; refused (InputError) if none.
std::vector<std::filesystem::path> find_campaigns(const std::vector<std::filesystem::path>& paths);

struct TrajectoryFigures {
  std::string campaign;
  std::string file;                        ///< the trajectory's file name
  double lyapunov_start = 0.0;             ///< V at the first step
  double lyapunov_end = 0.0;               ///< V at touchdown
  double lyapunov_decreasing_share = 0.0;  ///< of the flight's steps, V_k+1 < V_k
  double chattering_per_s = 0.0;           ///< sum |Fe_k - Fe_k-1| over the flight, per second
};

/// Of one trajectory file, over the flight (until the first foot contact).
TrajectoryFigures trajectory_figures(const std::filesystem::path& file);

/// Writes DIR/index.html and its plots; returns the figures of every
/// trajectory drawn. `made_by`: the command, for the page's record.
std::vector<TrajectoryFigures> write_report(const std::vector<std::filesystem::path>& campaigns,
                                            const std::filesystem::path& dir, bool replace,
                                            const std::string& made_by);

}  // namespace hydestoc
