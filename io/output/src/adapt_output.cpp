#include "mfp/io/adapt_output.hpp"

#include "mfp/io/plot.hpp"
#include "mfp/io/writers.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace mfp::io {

LevelRecord level_record(const adapt::LevelResult& r, bool exact) {
  LevelRecord o;
  const generator::QualityStats& q = r.generator.final_pass().quality;
  o.level = r.level;
  o.points = r.cloud.size();
  o.exact = exact;
  o.err_max = r.err_max;
  o.err_rms = r.err_rms;
  o.est_max = r.est_max;
  o.est_rms = r.est_rms;
  o.effectivity = r.effectivity;
  o.alpha = q.alpha_r;
  o.nc_mean = q.nc_mean;
  o.t_generate = r.t_generate;
  o.t_solve = r.t_solve;
  o.t_estimate = r.t_estimate;
  o.t_fit = r.t_fit;
  o.t_total = r.t_total;
  o.alpha_histogram = q.alpha_histogram;
  o.nc_histogram = q.nc_histogram;
  o.fit_initial_cost = r.fit.initial_cost;
  o.fit_final_cost = r.fit.final_cost;
  o.fit_seconds = r.fit.seconds;
  o.fit_iterations = r.fit.iterations;
  o.fit_ran = r.fit.ran;
  o.fit_restarted = r.fit.restarted;
  o.anisotropic_nodes = r.anisotropic_nodes;
  o.max_stretch = r.max_stretch;
  o.has_next = !r.next.empty();
  o.linear_solver = r.solve.linear_solver;
  o.iterations = r.solve.iterations;
  o.residual = r.solve.residual;
  o.ranks = r.solve.ranks;
  o.source_means = r.solve.source_means;
  o.stencils_enlarged = r.solve.stencils_enlarged;
  o.stencils_reweighted = r.solve.stencils_reweighted;
  o.stencils_nonpositive = r.solve.stencils_nonpositive;
  o.max_condition = r.solve.max_condition;
  o.collocation_rows = r.solve.collocation_rows;
  o.square_est_max = r.square_est_max;
  return o;
}

LevelRecord without_timings(LevelRecord r) {
  r.t_generate = r.t_solve = r.t_estimate = r.t_fit = r.t_total = r.fit_seconds = 0.0;
  r.timed = false;
  return r;
}

nlohmann::json to_json(const LevelRecord& r) {
  nlohmann::json j;
  j["level"] = r.level;
  j["points"] = r.points;
  j["exact"] = r.exact;
  j["err_max"] = r.err_max;
  j["err_rms"] = r.err_rms;
  j["est_max"] = r.est_max;
  j["est_rms"] = r.est_rms;
  j["effectivity"] = r.effectivity;
  j["alpha_1.1"] = r.alpha;
  j["nc_mean"] = r.nc_mean;
  if (r.timed)
    j["times"] = {{"generate", r.t_generate}, {"solve", r.t_solve}, {"estimate", r.t_estimate}, {"fit", r.t_fit}, {"total", r.t_total}};
  else j["times"] = nullptr;
  j["quality"] = {{"alpha_histogram", r.alpha_histogram}, {"nc_histogram", r.nc_histogram}};
  j["fit"] = {{"initial_cost", r.fit_initial_cost},
              {"final_cost", r.fit_final_cost},
              {"iterations", r.fit_iterations},
              {"seconds", r.fit_seconds},
              {"ran", r.fit_ran},
              {"restarted", r.fit_restarted}};
  j["next_metric"] = {{"written", r.has_next}, {"anisotropic_nodes", r.anisotropic_nodes}, {"max_stretch", r.max_stretch}};
  j["solve"] = {{"linear_solver", r.linear_solver},
                {"iterations", r.iterations},
                {"residual", r.residual},
                {"ranks", r.ranks},
                {"source_means", r.source_means},
                {"stencils",
                 {{"enlarged", r.stencils_enlarged},
                  {"reweighted", r.stencils_reweighted},
                  {"nonpositive", r.stencils_nonpositive},
                  {"max_condition", r.max_condition}}}};
  // Least-squares collocation only (the square scheme's files are unchanged).
  if (r.collocation_rows > 0) {
    j["solve"]["collocation"] = {{"scheme", "least_squares"}, {"rows", r.collocation_rows}};
    if (r.square_est_max > 0.0) j["solve"]["collocation"]["rescued_square_est_max"] = r.square_est_max;
  }
  return j;
}

LevelRecord level_record_from_json(const nlohmann::json& j) {
  LevelRecord r;
  r.level = j.at("level").get<int>();
  r.points = j.at("points").get<std::size_t>();
  r.exact = j.at("exact").get<bool>();
  r.err_max = j.at("err_max").get<double>();
  r.err_rms = j.at("err_rms").get<double>();
  r.est_max = j.at("est_max").get<double>();
  r.est_rms = j.at("est_rms").get<double>();
  r.effectivity = j.at("effectivity").get<double>();
  r.alpha = j.at("alpha_1.1").get<double>();
  r.nc_mean = j.at("nc_mean").get<double>();
  const auto& t = j.at("times");
  r.timed = !t.is_null();
  if (r.timed) {
    r.t_generate = t.at("generate").get<double>();
    r.t_solve = t.at("solve").get<double>();
    r.t_estimate = t.at("estimate").get<double>();
    r.t_fit = t.at("fit").get<double>();
    r.t_total = t.at("total").get<double>();
  }
  r.alpha_histogram = j.at("quality").at("alpha_histogram").get<std::vector<std::size_t>>();
  r.nc_histogram = j.at("quality").at("nc_histogram").get<std::vector<std::size_t>>();
  const auto& f = j.at("fit");
  r.fit_initial_cost = f.at("initial_cost").get<double>();
  r.fit_final_cost = f.at("final_cost").get<double>();
  r.fit_iterations = f.at("iterations").get<int>();
  r.fit_seconds = f.at("seconds").get<double>();
  r.fit_ran = f.value("ran", true);
  r.fit_restarted = f.value("restarted", 0);
  const auto& n = j.at("next_metric");
  r.has_next = n.at("written").get<bool>();
  r.anisotropic_nodes = n.at("anisotropic_nodes").get<std::size_t>();
  r.max_stretch = n.at("max_stretch").get<double>();
  if (j.contains("solve")) {  // absent in the records of earlier versions
    const auto& s = j.at("solve");
    r.linear_solver = s.value("linear_solver", "");
    r.iterations = s.value("iterations", 0);
    r.residual = s.value("residual", 0.0);
    r.ranks = s.value("ranks", 1);
    r.source_means = s.value("source_means", std::size_t{0});
    if (s.contains("stencils")) {
      const auto& st = s.at("stencils");
      r.stencils_enlarged = st.value("enlarged", std::size_t{0});
      r.stencils_reweighted = st.value("reweighted", std::size_t{0});
      r.stencils_nonpositive = st.value("nonpositive", std::size_t{0});
      r.max_condition = st.value("max_condition", 0.0);
    }
    if (s.contains("collocation")) {
      const auto& c = s.at("collocation");
      r.collocation_rows = c.value("rows", std::size_t{0});
      r.square_est_max = c.value("rescued_square_est_max", 0.0);
    }
  }
  return r;
}

std::string convergence_csv(const std::vector<LevelRecord>& rows) {
  std::string out =
      "level,points,err_max,err_rms,est_max,effectivity,alpha_1.1,nc_mean,t_generate,t_solve,t_estimate,t_fit,t_total,est_rms\n";
  for (const LevelRecord& r : rows) {
    auto known = [&](double v) { return r.exact ? format_double(v) : std::string(); };
    auto time = [&](double v) { return r.timed ? format_double(v) : std::string(); };
    out += std::to_string(r.level) + ',' + std::to_string(r.points) + ',' + known(r.err_max) + ',' + known(r.err_rms) + ',' +
           format_double(r.est_max) + ',' + known(r.effectivity) + ',' + format_double(r.alpha) + ',' + format_double(r.nc_mean) + ',' +
           time(r.t_generate) + ',' + time(r.t_solve) + ',' + time(r.t_estimate) + ',' + time(r.t_fit) + ',' + time(r.t_total) + ',' +
           format_double(r.est_rms) + '\n';
  }
  return out;
}

std::string background_csv(const std::vector<core::Vec2>& x, const std::vector<core::Metric2>& m) {
  std::string out = "x,y,m11,m12,m22\n";
  for (std::size_t i = 0; i < x.size(); ++i)
    out += format_double(x[i].x()) + ',' + format_double(x[i].y()) + ',' + format_double(m[i].a()) + ',' + format_double(m[i].b()) + ',' +
           format_double(m[i].c()) + '\n';
  return out;
}

std::string background3_csv(const std::vector<core::Vec3>& x, const std::vector<core::Matrix3>& m) {
  std::string out = "x,y,z,m11,m12,m13,m22,m23,m33\n";
  for (std::size_t i = 0; i < x.size(); ++i) {
    const core::Matrix3& t = m[i];
    for (double v : {x[i].x(), x[i].y(), x[i].z(), t(0, 0), t(0, 1), t(0, 2), t(1, 1), t(1, 2)}) out += format_double(v) + ',';
    out += format_double(t(2, 2)) + '\n';
  }
  return out;
}

std::string level_folder(int level) {
  char name[32];
  std::snprintf(name, sizeof name, "level-%02d", level);
  return name;
}

namespace {

std::string sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", v);
  return buf;
}

std::vector<double> fractions(const std::vector<std::size_t>& counts, std::size_t bins) {
  std::vector<double> out(bins, 0.0);
  double total = 0.0;
  for (std::size_t c : counts) total += static_cast<double>(c);
  for (std::size_t k = 0; k < counts.size(); ++k) out[std::min(k, bins - 1)] += total > 0 ? static_cast<double>(counts[k]) / total : 0.0;
  return out;
}

}  // namespace

std::string adapt_report_html(const std::string& case_name, const std::vector<ReportRun>& runs) {
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>mfp adapt: " << xml_escape(case_name)
    << "</title>\n<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}"
       "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:3px 8px;text-align:right;white-space:nowrap}"
       "th{background:#f3f3f3}figure{display:inline-block;margin:6px;vertical-align:top}"
       "figure img{width:340px;border:1px solid #ddd}figcaption{font-size:12px;text-align:center}</style></head><body>\n";
  o << "<h1>mfp adapt: " << xml_escape(case_name) << "</h1>\n";
  bool exact = true;
  for (const auto& run : runs)
    for (const auto& l : run.levels) exact = exact && l.exact;
  const std::string err_name = exact ? "max nodal error |u - uh|" : "estimated max nodal error";
  std::vector<PlotSeries> series;
  for (const auto& run : runs) {
    PlotSeries s{run.label, {}, run.label.find("uniform") != std::string::npos, 4};
    for (const auto& l : run.levels) s.xy.emplace_back(static_cast<double>(l.points), exact ? l.err_max : l.est_max);
    series.push_back(std::move(s));
    if (exact) {
      PlotSeries e{run.label + " estimate", {}, true, 0};
      for (const auto& l : run.levels) e.xy.emplace_back(static_cast<double>(l.points), l.est_max);
      series.push_back(std::move(e));
      PlotSeries rms{run.label + " err_rms", {}, true, 0};
      for (const auto& l : run.levels) rms.xy.emplace_back(static_cast<double>(l.points), l.err_rms);
      series.push_back(std::move(rms));
    }
  }
  // Reference slopes through the first run's last level, over its last four levels (those of
  // the rate): N^-1 (second order's optimum for a max error in 2D) and N^-1.5.
  if (!runs.empty() && runs.front().levels.size() >= 2) {
    const auto& levels = runs.front().levels;
    const auto& first = levels[levels.size() - std::min<std::size_t>(4, levels.size())];
    const auto& last = levels.back();
    const double n0 = static_cast<double>(first.points), n1 = static_cast<double>(last.points);
    const double e1 = exact ? last.err_max : last.est_max;
    for (const double rate : {1.0, 1.5})
      series.push_back({rate == 1.0 ? "reference N^-1" : "reference N^-1.5", {{n0, e1 * std::pow(n0 / n1, -rate)}, {n1, e1}}, true, 0});
  }
  o << "<h2>Error against points</h2>\n"
    << loglog_svg(case_name + ": " + err_name, "points N", err_name, series)
    << "<p>Rates: least-squares slope of log(error) against log(N) over the last four levels "
       "(error ~ N^-rate); dotted lines show the fits; the reference lines N^-1 and N^-1.5 span the last four levels of "
    << xml_escape(runs.empty() ? std::string() : runs.front().label) << ".</p>\n";
  for (const auto& run : runs) {
    o << "<h2>" << xml_escape(run.label)
      << "</h2>\n<div style=\"overflow-x:auto\"><table><tr><th>level</th><th>points</th><th>err_max</th><th>err_rms</th>"
         "<th>est_max</th><th>effectivity</th><th>alpha_1.1</th><th>mean NC_1.1</th><th>max h1/h2 next</th>"
         "<th>fit cost</th><th>fit iterations</th><th>t_generate</th><th>t_solve</th><th>t_estimate</th><th>t_fit</th>"
         "<th>t_total [s]</th></tr>\n";
    for (const auto& l : run.levels) {
      char times[160] = "<td>-</td><td>-</td><td>-</td><td>-</td><td>-</td>";
      if (l.timed)
        std::snprintf(times, sizeof times, "<td>%.2f</td><td>%.2f</td><td>%.2f</td><td>%.2f</td><td>%.2f</td>", l.t_generate, l.t_solve,
                      l.t_estimate, l.t_fit, l.t_total);
      char q[96];
      std::snprintf(q, sizeof q, "<td>%.3f</td><td>%.2f</td><td>%.1f</td>", l.alpha, l.nc_mean, l.max_stretch);
      o << "<tr><td>" << l.level << "</td><td>" << l.points << "</td><td>" << (l.exact ? sci(l.err_max) : "-") << "</td><td>"
        << (l.exact ? sci(l.err_rms) : "-") << "</td><td>" << sci(l.est_max) << "</td><td>";
      if (l.exact) {
        char eff[16];
        std::snprintf(eff, sizeof eff, "%.2f", l.effectivity);
        o << eff;
      } else {
        o << '-';
      }
      o << "</td>" << q << "<td>" << (l.has_next && l.fit_ran ? sci(l.fit_final_cost) : "-") << "</td><td>"
        << (l.has_next && l.fit_ran ? std::to_string(l.fit_iterations) : "-") << "</td>" << times << "</tr>\n";
    }
    o << "</table></div>\n";
    std::vector<std::string> rows;
    std::vector<std::vector<double>> alpha, nc;
    for (const auto& l : run.levels) {
      rows.push_back("level " + std::to_string(l.level));
      alpha.push_back(fractions(l.alpha_histogram, 10));
      nc.push_back(fractions(l.nc_histogram, 11));
    }
    o << histogram_svg(run.label + ": alpha_1.1 of interior nodes",
                       {"0-.1", ".1-.2", ".2-.3", ".3-.4", ".4-.5", ".5-.6", ".6-.7", ".7-.8", ".8-.9", ".9-1"}, rows, alpha)
      << histogram_svg(run.label + ": NC_1.1 of interior nodes", {"0", "1", "2", "3", "4", "5", "6", "7", "8", "9", "10+"}, rows, nc);
    o << "<div>\n";
    for (const auto& l : run.levels) {
      const std::string folder = (run.folder.empty() ? "" : run.folder + "/") + level_folder(l.level);
      for (const char* file : {"cloud.svg", "error.svg"}) {
        const std::string path = folder + "/" + file;
        o << "<figure><a href=\"" << path << "\"><img src=\"" << path << "\" alt=\"" << level_folder(l.level) << " " << file
          << "\"></a><figcaption>level " << l.level << ": " << l.points << " points, "
          << (std::string(file) == "cloud.svg" ? "alpha_1.1"
              : l.exact                        ? "|uh - u|"
                                               : "estimated error")
          << "</figcaption></figure>\n";
      }
    }
    o << "</div>\n";
  }
  o << "<p>Columns: docs/outputs.md; the estimator and the metric fit: docs/adapt.md.</p>\n</body></html>\n";
  return o.str();
}

}  // namespace mfp::io
