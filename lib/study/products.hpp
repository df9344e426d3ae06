#pragma once
// What a study makes of its runs: a table, a figure, a claims report. A study file declares
// each as the command that makes it,
//     [[product]]
//     output = "tradeoff.md"        # in figures/PROFILE/ (a .json goes to fits/PROFILE/)
//     command = "rbc-fit tradeoff {averages} -o {fits}/tradeoff.json --table {output}"
//     needs = ["other-output.md"]   # optional: products of this study it reads
//     reads = ["figures/x.gp"]      # optional: project files it reads that the command does not name
//     caption = "..."               # optional: what a figure shows (the report's caption)
// and rbc-study writes the Make rule for each into the study's fragment, with the target
// `study-NAME` for all of them. The command is one stage (rbc-...) and its arguments; the
// placeholders name what it reads, and every file they name is a prerequisite:
//     {averages}, {averages:STUDY}   the avg.json of every case of this study (or STUDY)
//     {extracts}, {extracts:STUDY}   their extract.h5 (what the membrane figures read)
//     {fields}, {fields:STUDY}       their field.h5 (the last field and the membranes beside it)
//     {pending}, {pending:STUDY}     under make verdicts, the scene.toml of this study's (or
//                                    STUDY's) runs still to finish; elsewhere nothing
//     {finished}                     the avg.json of this study's cases that did not stop on a
//                                    guard (with {failed}: the raw.h5.failed of those that did,
//                                    as "--failed FILES", nothing when none did)
//     {fit:KIND}, {fit:STUDY:KIND}   fits/PROFILE/STUDY-KIND.json (rbc-fit KIND of its runs)
//     {file:PATH}                    a file of the project (a gnuplot script, a profile)
//     {profile_file}                 the profile's file;  {profile} its name (no prerequisite)
//     {output}                       the product;  {fits}, {figures}  the profile's folders
#include <string>
#include <vector>

namespace rbc::study {

struct Product {
  std::string output;   ///< file name, no folder
  std::string command;  ///< the template (see above)
  std::vector<std::string> needs;
  std::vector<std::string> reads;
  std::string caption;
};

/// The [[product]] entries of a study file (none: empty). Throws std::invalid_argument with a
/// one-line reason on unknown keys, a command that is not a stage, an unknown placeholder, an
/// output with a folder, or two products of one output.
std::vector<Product> read_products(const std::string& study_path);

/// The Make text for a study's products: STUDY_PRODUCTS, `study-STUDY`, and one rule each (a
/// study without products: its runs' avg.json).
std::string product_rules(const std::string& study, const std::vector<Product>& products);

/// The caption of the study's product `output` ("" if none or not declared).
std::string product_caption(const std::string& study_path, const std::string& output);

/// Where a product lands: "$(FIG_DIR)/NAME", or "$(FITS_DIR)/NAME" for a .json.
std::string product_path(const std::string& output);

}  // namespace rbc::study
