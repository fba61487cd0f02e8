#include "workbench/figures/box2d_crosscheck.hpp"

#include <fmt/format.h>

#include <cmath>

namespace crater::figures {

std::string drop_label(const DropComparison& d) {
  return fmt::format("D{:g}_r{:g}_v{:g}", d.diameter, d.density_ratio, d.v0);
}

std::string box2d_crosscheck_csv(const std::vector<DropComparison>& drops) {
  std::string out =
      "diameter,density_ratio,v0,crater_depth,crater_settling_time,crater_final_angle,crater_at_rest,crater_steps,"
      "crater_wall_seconds,box2d_depth,box2d_settling_time,box2d_final_angle,box2d_at_rest,box2d_steps,"
      "box2d_wall_seconds,depth_difference,depth_relative_difference,settling_time_difference,angle_difference\n";
  for (const DropComparison& d : drops) {
    const SettlingRun &c = d.crater, &b = d.box2d;
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", d.diameter, d.density_ratio, d.v0,
                       c.track.depth, c.settling_time, c.final_angle, c.at_rest ? 1 : 0, c.track.steps,
                       c.track.wall_seconds, b.track.depth, b.settling_time, b.final_angle, b.at_rest ? 1 : 0,
                       b.track.steps, b.track.wall_seconds, b.track.depth - c.track.depth,
                       (b.track.depth - c.track.depth) / c.track.depth, b.settling_time - c.settling_time,
                       b.final_angle - c.final_angle);
  }
  return out;
}

std::string box2d_crosscheck_markdown(const std::vector<DropComparison>& drops, const std::string& title) {
  std::string out = "# " + title + "\n\n";
  out +=
      "| D_b | ρ_b/ρ_g | v0 | d crater | d Box2D | Δd (%) | t_s crater | t_s Box2D | Δt_s | θ crater [rad] | "
      "θ Box2D [rad] | Δθ | wall crater [s] | wall Box2D [s] |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const DropComparison& d : drops) {
    const SettlingRun &c = d.crater, &b = d.box2d;
    const auto rest = [](const SettlingRun& r) { return r.at_rest ? "" : " (max_time)"; };
    out += fmt::format(
        "| {:g} | {:g} | {:g} | {:.3f}{} | {:.3f}{} | {:+.3f} ({:+.1f} %) | {:.2f} | {:.2f} | {:+.2f} | {:+.4f} | {:+.4f} | "
        "{:+.4f} | {:.1f} | {:.1f} |\n",
        d.diameter, d.density_ratio, d.v0, c.track.depth, rest(c), b.track.depth, rest(b), b.track.depth - c.track.depth,
        100.0 * (b.track.depth - c.track.depth) / c.track.depth, c.settling_time, b.settling_time,
        b.settling_time - c.settling_time, c.final_angle, b.final_angle, b.final_angle - c.final_angle,
        c.track.wall_seconds, b.track.wall_seconds);
  }
  out +=
      "\nd: settled depth of the ball's lowest point below its release point [d_g]; t_s: settling time (first return "
      "of ṡ to zero after the ball moved, sim::stopping_time) [sqrt(d_g/g)]; θ: the ball's final rotation, "
      "counter-clockwise positive; wall: each engine's run alone, one core.\n";
  return out;
}

render::ChartFiles settling_chart(const DropComparison& drop, const std::string& stem) {
  const std::string title = fmt::format("crater and Box2D: D_b = {:g}, ρ_b/ρ_g = {:g}, v_0 = {:g}", drop.diameter,
                                        drop.density_ratio, drop.v0);
  return track_chart({drop.crater.track, drop.box2d.track}, stem, title);
}

}  // namespace crater::figures
