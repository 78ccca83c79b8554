// `synopset export`: one frame's level-7 atoms as PDB or mmCIF (issue 24), no server; the same
// structure module as REST `/frames/{n}/structure`.
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "dataset_inputs.hpp"
#include "synopset/structure/frame_structure.hpp"
#include "synopset/structure/writers.hpp"

namespace synopset::app {
namespace {

namespace st = synopset::structure;

struct ExportArgs {
  std::vector<std::string> inputs;
  FileOverrides overrides;
  std::string format, bfactor = "status", strands, output;
  long long frame = 0;
  std::size_t from = 0, to = 0;
  CLI::Option* from_option = nullptr;
  CLI::Option* to_option = nullptr;
  CommonOptions common;
};

/// --format, else the output's extension (.pdb, .cif, .mmcif).
st::Format output_format(const ExportArgs& args) {
  if (!args.format.empty()) return *st::parse_format(args.format);  // CLI checks the choices
  const std::string ext = std::filesystem::path(args.output).extension().string();
  if (auto f = st::parse_format(ext.empty() ? ext : ext.substr(1))) return *f;
  throw std::invalid_argument("--format pdb|cif is needed: the output name '" + args.output +
                              "' does not tell");
}

st::StructureRequest request_for(const ExportArgs& args, const scene::Source& source,
                                 const std::string& name) {
  const bool range = args.from_option->count() > 0 || args.to_option->count() > 0;
  if (args.bfactor != "occupancy" && range)
    throw std::invalid_argument("--from and --to go with --bfactor occupancy");
  st::StructureRequest r;
  r.frame = checked_frame(args.frame, source);
  r.dataset = name;
  if (!args.strands.empty()) r.strands = st::parse_strand_list(args.strands, source.topology());
  if (args.bfactor == "occupancy") {
    r.bfactor = st::BFactor::occupancy;
    r.from = args.from;
    r.to = args.to_option->count() > 0 ? args.to : source.store()->frame_count();
    if (r.to == 0) throw std::invalid_argument("--to must be above --from");
  }
  return r;
}

void write_output(const std::string& path, const std::string& text) {
  if (path == "-") {
    std::cout << text << std::flush;
    return;
  }
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error(path + ": cannot write");
}

int run_export(const ExportArgs& args) {
  try {
    const st::Format format = output_format(args);
    DatasetInputs inputs = resolve_dataset_inputs(args.inputs);
    apply_overrides(args.overrides, inputs.files);
    std::vector<std::string> warnings;
    const auto source = scene::Source::load(inputs.files, store_options(args.common), warnings);
    for (const auto& w : warnings) std::cerr << "warning: " << w << "\n";
    const st::Structure s = st::frame_structure(source, request_for(args, *source, inputs.name));
    write_output(args.output, st::write_structure(s, format));
    std::cerr << "wrote " << args.output << ": " << s.atoms.size() << " atoms, " << s.residues.size()
              << " residues (nucleotides), " << s.chains.size()
              << " chains (strands); design: " << source->design().source << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "synopset export: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

void add_export_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ExportArgs>();
  auto* cmd = app.add_subcommand("export", "Write one frame's atoms (level 7) as PDB or mmCIF, in Angstrom");
  add_dataset_inputs(*cmd, args->inputs);
  cmd->add_option("--frame", args->frame, "Frame index (0-based)")->required();
  cmd->add_option("--format", args->format, "pdb or cif (mmCIF); default: from the output's extension")
      ->check(CLI::IsMember({"pdb", "cif", "mmcif"}));
  add_file_overrides(*cmd, args->overrides, /*layouts=*/false);
  cmd->add_option("--bfactor", args->bfactor,
                  "status (1.00 correct, 0.75 single, 0.50 unbonded, 0.00 incorrect/single_bonded) or "
                  "occupancy (fraction of frames in [--from, --to) bonded to the design partner)")
      ->check(CLI::IsMember({"status", "occupancy"}));
  args->from_option = cmd->add_option("--from", args->from, "First frame of the occupancy (default 0)");
  args->to_option =
      cmd->add_option("--to", args->to, "End of the occupancy, exclusive (default: all frames)");
  cmd->add_option("--strands", args->strands,
                  "Strands to write: 1-based ids and ranges, e.g. 1,3-5 (default all)");
  cmd->add_option("-o,--output", args->output, "Output file (.pdb, .cif; - for stdout)")->required();
  add_common_options(*cmd, args->common);
  cmd->callback([args, &exit_code] { exit_code = run_export(*args); });
}

}  // namespace synopset::app
