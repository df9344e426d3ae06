// rbc-init SCENE.toml -o init.h5 : checks a scene, derives its lattice parameters and writes
// the initial state of the case.

#include "io/output_file.hpp"
#include "io/run_files.hpp"
#include "io/text_file.hpp"
#include "run/stage.hpp"
#include "suspension/placement.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Checks a scene and writes the initial state of its case (init.h5)."};
  std::string scene_path, out;
  bool overwrite = false;
  app.add_option("scene", scene_path, "scene file (TOML: [channel], [cells], [flow], [adhesion], [numerics], [run])")->required();
  app.add_option("-o,--output", out, "init.h5 to write")->required();
  app.add_flag("--overwrite", overwrite, "replace an existing output");
  return rbc::run::stage_main("rbc-init", argc, argv, app, [&] {
    rbc::io::CaseHeader header;
    header.scene = rbc::units::read_scene_file(scene_path);
    header.scene_text = rbc::io::read_text_file(scene_path);
    header.parameters = rbc::units::derive(header.scene);
    const std::vector<rbc::membrane::Vec2> nodes =
        rbc::suspension::initial_cells(header.scene, header.parameters);
    rbc::io::OutputFile output(out, overwrite);
    rbc::io::write_init(output.partial(), header, rbc::io::provenance(argc, argv), nodes);
    output.commit();
  });
}
