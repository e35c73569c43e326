// `bodyfollow analyze DIR [--out FILE]`: the study analysis of a study folder. So far the
// questionnaire part: DIR/questionnaire.csv (layout: docs/statistics.md) summarised per
// condition, with the paired NASA-TLX comparison of baseline and coupled, as Markdown. The
// trial-table analyses (task times, F-test then Student/Welch, mixed model) come with the
// study runner's trial table.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "bodyfollow/stats/questionnaire_analysis.hpp"
#include "commands.hpp"

namespace bodyfollow::app {
namespace {

struct AnalyzeOptions {
  std::string dir;
  std::string out;  // empty: standard output
  std::string first = "baseline";
  std::string second = "coupled";
  int likert_lowest = 1;
  int likert_highest = 5;
};

std::string fixed(double v, int digits = 2) {
  if (!std::isfinite(v)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string p_value(double p) {
  if (p < 0.001) return "< 0.001";
  return fixed(p, 3);
}

std::string likert_cell(const stats::LikertSummary& s) {
  return fixed(s.median, 1) + " [" + fixed(s.q1, 2) + ", " + fixed(s.q3, 2) + "]; " +
         fixed(s.mean) + " ± " + fixed(s.sd);
}

std::string markdown(const stats::QuestionnaireAnalysis& a, const std::string& source) {
  std::ostringstream md;
  md << "# Questionnaire analysis\n\nSource: `" << source << "`. NASA-TLX weighted with the "
     << "paper's weights (mental 5, physical 1, temporal 0, performance 3, effort 4, "
     << "frustration 2) unless the file gives each participant's own (`w_*` columns).\n\n";
  md << "## NASA-TLX per condition\n\n| condition | n | raw TLX, mean ± SD | weighted TLX, mean ± "
        "SD |\n|---|---|---|---|\n";
  for (const stats::ConditionSummary& c : a.conditions)
    md << "| " << c.condition << " | " << c.participants << " | " << fixed(c.raw_tlx.mean) << " ± "
       << fixed(c.raw_tlx.sd) << " | " << fixed(c.weighted_tlx.mean) << " ± "
       << fixed(c.weighted_tlx.sd) << " |\n";
  md << "\n## Likert items per condition\n\nmedian [Q1, Q3]; mean ± SD (quartiles as R's "
        "quantile type 7).\n\n| condition | ease of use | ease of learning | confidence | "
        "preference |\n|---|---|---|---|---|\n";
  for (const stats::ConditionSummary& c : a.conditions)
    md << "| " << c.condition << " | " << likert_cell(c.ease_of_use) << " | "
       << likert_cell(c.ease_of_learning) << " | " << likert_cell(c.confidence) << " | "
       << likert_cell(c.preference) << " |\n";
  if (a.comparison) {
    const stats::PairedTlxComparison& c = *a.comparison;
    md << "\n## Paired comparison, " << c.first << " − " << c.second << "\n\n"
       << c.participants.size() << " participants answered both";
    if (!c.unmatched.empty()) {
      md << "; left out (only one condition):";
      for (const std::string& id : c.unmatched) md << ' ' << id;
    }
    md << ".\n\n| score | mean difference | 95% CI | t | df | p | d_z |\n"
          "|---|---|---|---|---|---|---|\n";
    const auto row = [&](const char* name, const stats::PairedComparison& p) {
      md << "| " << name << " | " << fixed(p.t.mean_difference) << " | [" << fixed(p.t.ci_low)
         << ", " << fixed(p.t.ci_high) << "] | " << fixed(p.t.t) << " | " << fixed(p.t.df, 0)
         << " | " << p_value(p.t.p_value) << " | " << fixed(p.cohen_dz) << " |\n";
    };
    row("weighted TLX", c.weighted_tlx);
    row("raw TLX", c.raw_tlx);
  }
  return md.str();
}

void run(const AnalyzeOptions& o) {
  const std::filesystem::path file = std::filesystem::path(o.dir) / "questionnaire.csv";
  if (!std::filesystem::exists(file))
    throw std::runtime_error(file.string() +
                             ": not found (the study folder's questionnaire, docs/statistics.md)");
  stats::QuestionnaireOptions qo;
  qo.likert = stats::LikertScale{o.likert_lowest, o.likert_highest};
  const auto responses = stats::read_questionnaire(file, qo);
  const std::string text = markdown(
      stats::analyse_questionnaire(responses, qo.likert, o.first, o.second), file.string());
  if (o.out.empty()) {
    std::fputs(text.c_str(), stdout);
    return;
  }
  std::ofstream out(o.out);
  out << text;
  if (!out) throw std::runtime_error(o.out + ": cannot write");
  std::printf("wrote %s\n", o.out.c_str());
}

}  // namespace

void add_analyze_command(CLI::App& app) {
  auto opts = std::make_shared<AnalyzeOptions>();
  auto* cmd = app.add_subcommand(
      "analyze",
      "Study analysis of a folder; so far its questionnaire.csv (NASA-TLX, Likert, paired "
      "TLX comparison) as Markdown");
  cmd->add_option("dir", opts->dir, "Study folder holding questionnaire.csv")->required();
  cmd->add_option("--out", opts->out, "Write the Markdown here instead of standard output");
  cmd->add_option("--first", opts->first, "First condition of the paired comparison")
      ->capture_default_str();
  cmd->add_option("--second", opts->second, "Second condition of the paired comparison")
      ->capture_default_str();
  cmd->add_option("--likert-lowest", opts->likert_lowest, "Lowest Likert level")
      ->capture_default_str();
  cmd->add_option("--likert-highest", opts->likert_highest, "Highest Likert level")
      ->capture_default_str();
  cmd->callback([opts] { run(*opts); });
}

}  // namespace bodyfollow::app
