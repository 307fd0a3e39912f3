// The report's text, assembled from the figure sections.
#include "analysis/reproduce/report_writer.hpp"

#include <cmath>

#include <fmt/format.h>

namespace sandpile::reproduce {
namespace {

// Markdown tables break on '|' and newlines inside a cell.
std::string cell(std::string text) {
  for (std::size_t i = 0; (i = text.find('|', i)) != std::string::npos; i += 2)
    text.replace(i, 1, "\\|");
  for (auto& c : text)
    if (c == '\n') c = ' ';
  return text;
}

std::string variant_caveat(Variant variant) {
  switch (variant) {
    case Variant::full:
      return "The paper's sizes: N = 300/1100 composite and 400/1800 round grains, a finite "
             "platform of P = 820 mm.";
    case Variant::medium:
      return "**Medium variant: the paper's composite pile sizes (N = 300 and 1100, five "
             "seeds), round grains to N = 400 (the paper: 1800), Fig. 11 at N = 200 with nine "
             "shapes and five seeds, and a finite platform of 240 mm (the paper: 820 mm) whose "
             "steady heap holds a few hundred grains.** It is sized by the power analysis of "
             "studies/paper/README.md so that each test has a real chance to decide; where it "
             "still cannot, the row says undetermined.";
    case Variant::quick:
      return "**Quick variant: piles of tens of grains on a platform a few centimetres long, one "
             "to "
             "three seeds. "
             "This is not the paper's regime** (its piles have 300–1800 grains, its platform is "
             "820 mm): small piles are steeper and their avalanches are a few grains, so the "
             "numbers below test the whole path, and say what small piles do, but they do not "
             "test the paper's values. The medium variant (`sandpile reproduce --medium`) is "
             "sized to decide them; the full variant (`sandpile reproduce`) runs the paper's "
             "sizes.";
    case Variant::ci:
      return "**CI form: the smallest piles that exercise every step, one seed each. "
             "Its numbers prove that the path works and mean nothing about the physics.**";
  }
  return "";
}

// The follow-ups that explain a row, one line each: their computed reason, or how far they got.
std::string follow_up_lines(const ReportInputs& in, const std::string& quantity) {
  std::string lines;
  for (const auto& f : in.follow_ups)
    for (const auto& row : f.explains)
      if (row == quantity) lines += " Follow-up: " + follow_up_line(f) + ".";
  return lines;
}

// The rows that disagree, said plainly, with what the follow-up studies measured about why.
std::string disagreements(const ReportInputs& in) {
  std::string list;
  for (const auto& s : in.sections)
    for (const auto& r : s.rows)
      if (r.verdict == Verdict::disagree)
        list += fmt::format("- {}: the paper says {}, we find {}{}.{}\n", r.quantity, r.paper,
                            r.ours, r.note.empty() ? "" : fmt::format(" ({})", r.note),
                            follow_up_lines(in, r.quantity));
  if (list.empty()) return "\nNo row disagrees with the paper.\n";
  std::string why;
  switch (in.variant) {
    case Variant::full:
      why = "The rows are measured at the paper's sizes; the errata are listed apart below.";
      break;
    case Variant::medium:
      why =
          "The rows are measured on the medium variant's piles, which match the paper's "
          "composite sizes but not its round grains (400 against 1800) or its platform (240 mm "
          "against 820 mm). A reason is given only where a follow-up study "
          "(studies/paper/why/) measured it.";
      break;
    case Variant::quick:
    case Variant::ci:
      why =
          "These are measured on piles far smaller than the paper's: small piles are steeper "
          "and noisier, a small platform sheds single grains, and a few seeds give wide "
          "errors. They are what small piles do, not evidence against the paper; the medium "
          "and full variants decide.";
      break;
  }
  return fmt::format("\n### Where we disagree\n\n{}\n\n{}", why, list);
}

// Printed formulas that contradict the paper's own text: not results we failed to reproduce.
std::string errata(const ReportInputs& in) {
  std::string list;
  for (const auto& s : in.sections)
    for (const auto& r : s.rows)
      if (r.verdict == Verdict::erratum)
        list += fmt::format("- {}: printed {}, computed {}{}.\n", r.quantity, r.paper, r.ours,
                            r.note.empty() ? "" : fmt::format(" ({})", r.note));
  if (list.empty()) return "";
  return "\n### Errata of the paper\n\nPrinted formulas that contradict what the paper says "
         "they compute (SPEC 8); not counted as not reproduced.\n\n" +
         list;
}

// Numbers that the same report shows to have no meaning, with what is shown instead.
std::string not_meaningful(const ReportInputs& in) {
  std::string list;
  for (const auto& s : in.sections)
    for (const auto& r : s.rows)
      if (r.verdict == Verdict::not_meaningful)
        list += fmt::format("- {}: the paper says {}, we find {}{}.\n", r.quantity, r.paper, r.ours,
                            r.note.empty() ? "" : fmt::format(" ({})", r.note));
  if (list.empty()) return "";
  return "\n### Not meaningful\n\nValues the report computes but whose premise its own tests "
         "reject; no number of seeds turns them into a measurement of the paper's value.\n\n" +
         list;
}

// The rows the data cannot decide, with the numbers that leave them open and what would decide.
std::string undetermined(const ReportInputs& in) {
  std::string list;
  for (const auto& s : in.sections)
    for (const auto& r : s.rows)
      if (r.verdict == Verdict::undetermined)
        list += fmt::format("- {}: the paper says {}, we find {}{}.{}\n", r.quantity, r.paper,
                            r.ours, r.note.empty() ? "" : fmt::format(" ({})", r.note),
                            r.to_decide.empty() ? "" : " To decide: " + r.to_decide + ".");
  if (list.empty()) return "";
  return fmt::format(
      "\n### What we cannot decide\n\nThese tests have errors too wide, or too little data, to "
      "tell the paper's claim from its opposite. They are neither reproduced nor refuted.\n\n{}",
      list);
}

// Each follow-up study, analysed from its store: what it decides and how far it got.
std::string follow_up_sections(const ReportInputs& in) {
  if (in.follow_ups.empty()) return "";
  std::string md =
      "## Why we disagree: follow-up studies\n\nEach is a study of studies/paper/why/ with its "
      "own store, analysed here at the current model version; its conclusion becomes the reason "
      "of a row above only when all of its runs are done.\n\n";
  for (const auto& f : in.follow_ups) md += fmt::format("### {}\n\n{}\n", f.heading, f.body);
  return md;
}

}  // namespace

std::string report_file_name(Variant variant) {
  return variant == Variant::full ? "REPORT.md"
                                  : fmt::format("REPORT-{}.md", variant_name(variant));
}

std::string figures_dir_name(Variant variant) {
  return variant == Variant::full ? "figures" : fmt::format("figures-{}", variant_name(variant));
}

std::string verdict_summary(const std::vector<FigureSection>& sections) {
  int rows = 0, agree = 0, disagree = 0, open = 0, erratum = 0, meaningless = 0;
  for (const auto& s : sections)
    for (const auto& r : s.rows) {
      ++rows;
      agree += r.verdict == Verdict::agree;
      disagree += r.verdict == Verdict::disagree;
      open += r.verdict == Verdict::undetermined;
      erratum += r.verdict == Verdict::erratum;
      meaningless += r.verdict == Verdict::not_meaningful;
    }
  std::string text = fmt::format("{} rows: {} reproduced, {} not reproduced, {} undetermined", rows,
                                 agree, disagree, open);
  if (erratum > 0) text += fmt::format(", {} {}", erratum, erratum == 1 ? "erratum" : "errata");
  if (meaningless > 0) text += fmt::format(", {} not meaningful", meaningless);
  return text;
}

std::string report_markdown(const ReportInputs& in) {
  std::string md = fmt::format(
      "# Reproducing Buchholtz & Pöschel (1994), {} variant\n\n"
      "Generated by `{}` from the result database `{}`; do not edit by hand, re-run the command "
      "(it resumes unfinished runs and rewrites this file; on a finished database it writes the "
      "same text).\n\n{}\n\n",
      variant_name(in.variant), in.command, in.database.generic_string(),
      variant_caveat(in.variant));
  md += fmt::format(
      "Model version {} (runs of other model versions in the database are left "
      "out). Code version of the runs: {}. {}.\n\n",
      in.model_version.empty() ? "unknown" : in.model_version,
      in.code_versions.empty() ? "none yet"
                               : fmt::format("`{}`", fmt::join(in.code_versions, "`, `")),
      verdict_summary(in.sections));

  md +=
      "## Paper against ours (SPEC section 7)\n\n"
      "Agreement: the paper prints bare values, taken to carry half a unit of their last digit "
      "δ (\"≈ 21°\": δ = 0.5°; \"−1.4\": 0.05; \"130\": 5); ours carry their standard error σ, "
      "widened to Student t when it rests on k seeds (σ·t₀.₉₇₅(k − 1)/1.96, so that 2σ is the "
      "t interval). A value is reproduced when |ours − paper| ≤ 2·√(σ² + δ²). Two values from "
      "the same piles are compared as paired differences. Qualitative claims are tested "
      "on 95 % intervals or as the note says, with three answers: reproduced, not reproduced, "
      "and undetermined when the interval is too wide to tell the claim from its opposite (an "
      "interval that merely contains the claimed value reproduces nothing); a claim about "
      "slopes is decided against a difference of 1°, the paper's resolution. A value is "
      "undetermined too when there is too little data, or an error so large (2σ above 30 % of "
      "|paper value|) that agreement would say little.\n\n"
      "| quantity | paper | ours | verdict | runs' integrator | criterion, notes |\n"
      "|---|---|---|---|---|---|\n";
  for (const auto& s : in.sections)
    for (const auto& r : s.rows)
      md += fmt::format("| {} | {} | {} | {} | {} | {} |\n", cell(r.quantity), cell(r.paper),
                        cell(r.ours), verdict_text(r.verdict),
                        r.integrator.empty() ? "–" : cell(r.integrator), cell(r.note));
  md += disagreements(in);
  md += undetermined(in);
  md += not_meaningful(in);
  md += errata(in);

  md +=
      "\n## Cost of the runs\n\nFrom the database (`runs.wall_s` of the done runs and the "
      "simulated time of their drops), so it does not change when the report is regenerated.\n\n"
      "| study | file | runs done / planned | failed | drops | Σ run wall time [s] | wall per "
      "drop [s] | simulated time [s] |\n|---|---|---|---|---|---|---|---|\n";
  double wall = 0;
  std::int64_t drops = 0;
  for (const auto& c : in.costs) {
    md += fmt::format("| `{}` | `{}` | {} / {} | {} | {} | {:.1f} | {} | {:.1f} |\n", c.study,
                      c.file.generic_string(), c.done, c.planned, c.failed, c.drops, c.run_wall_s,
                      c.drops > 0 ? fmt::format("{:.2f}", c.run_wall_s / c.drops) : "–",
                      c.settle_sim_s);
    wall += c.run_wall_s, drops += c.drops;
  }
  md += fmt::format(
      "\nRuns shared between studies (Fig. 2 is the first seed of Fig. 3, Fig. 5/6 of Fig. 7, "
      "Fig. 8 the same runs as Fig. 7) appear in each of their studies and were run once. "
      "Sweep wall time, from the first start to the last finish of these runs: {}.\n\n",
      std::isfinite(in.sweep_span_s)
          ? fmt::format("{:.0f} s ({:.1f} min)", in.sweep_span_s, in.sweep_span_s / 60)
          : "no runs done yet");

  for (const auto& s : in.sections) md += fmt::format("## {}\n\n{}\n", s.heading, s.body);
  md += follow_up_sections(in);

  md +=
      "## Where we depart from the paper, and why (SPEC section 8)\n\n"
      "- **Damping.** Eq. 3, 5 and 8 damp with |ẋ_i − ẋ_j|, which does not dissipate "
      "consistently; we damp the rate of the overlap or spring length along the axis "
      "(SPEC 8.1). Eq. 9's min(−γ_s m_eff |v_rel|, μ|F_N|) is read as the Haff–Werner form "
      "(SPEC 8.2), and the spokes of Eq. 5 are damped with the pair's effective mass (8.3). "
      "The literal forms are not run here, so the report cannot say how much they would "
      "change.\n"
      "- **Eq. 17.** Its printed second branch is garbled: it does not keep the grain mass "
      "(the errata above, printed formula against disk areas). The first branch and the "
      "corrected second branch agree with the areas; we compute the density from the "
      "areas (SPEC 8.4).\n"
      "- **Exponents.** The paper's m ≈ −1.4 is a line through a log-log histogram, which is "
      "biased and has no honest error. We fit the discrete power law by maximum likelihood "
      "with x_min chosen by the KS distance, give its bootstrap error and the goodness-of-fit "
      "p, test it against exponential and log-normal tails, and show the log-log slope of the "
      "same data beside it (Fig. 7 rows).\n"
      "- **Unstated parameters** (SPEC 8.5): drop height and offset, v_rest, the cap per drop, "
      "the size spread and the time step are the scene defaults of studies/scenes/README.md; "
      "the slope is the time average after the first half of each run (the paper: \"the time "
      "average of the angle observed during the simulation\").\n";
  return md;
}

}  // namespace sandpile::reproduce
