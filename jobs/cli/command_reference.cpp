// `benthic reference [--markdown]`: every job-file key with its type, defaults, range and unit.
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include <CLI/CLI.hpp>

#include "io/job/job_reference.hpp"
#include "jobs/cli/commands.hpp"

namespace benthic {

void add_reference_command(CLI::App& app, const Console& console) {
  CLI::App* command = app.add_subcommand(
      "reference",
      "print every job-file key: type, defaults of both presets, range, unit, meaning");
  command->footer(
      "Generated from the parameter descriptions in the code, so it always matches what the job "
      "reader accepts. docs/job-file.md holds the --markdown output between two marker lines.");
  struct Arguments {
    bool markdown = false;
    std::string update;
  };
  auto arguments = std::make_shared<Arguments>();
  command->add_flag("--markdown", arguments->markdown,
                    "print Markdown tables between two marker lines: the generated part of "
                    "docs/job-file.md");
  command
      ->add_option("--update", arguments->update,
                   "instead of printing, replace the generated part of FILE (between the "
                   "marker lines) with the current reference, e.g. --update docs/job-file.md")
      ->type_name("FILE");
  command->callback([arguments, console] {
    if (arguments->update.empty()) {
      console.out << (arguments->markdown ? reference_markdown() : reference_text());
      return;
    }
    std::ifstream in(arguments->update);
    if (!in) throw std::runtime_error("cannot read " + arguments->update);
    std::ostringstream document;
    document << in.rdbuf();
    const std::string updated = with_current_reference(document.str());
    in.close();
    std::ofstream out(arguments->update, std::ios::trunc);
    if (!(out << updated)) throw std::runtime_error("cannot write " + arguments->update);
    console.out << arguments->update << ": reference updated\n";
  });
}

}  // namespace benthic
