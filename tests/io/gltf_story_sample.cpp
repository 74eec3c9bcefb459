// Writes two exported stories for the Khronos validator test (tests/io/gltf_story_scenes.hpp):
// story_hand.glb, elements that an event turns, scales and hides (every channel kind,
// scale 0 included), and story_editor.glb, the editor's story (a painted cell with an
// arrow, a wandering bacterium, a filled vessel whose clones wander). Each must hold the
// "story" animation, or the program fails (exit 1) and so does the test that runs it.
//
//   gltf_story_sample OUT_DIR
#include <cstdio>
#include <filesystem>

#include "io/gltf_story_scenes.hpp"

namespace {

bool has_story(const std::filesystem::path& p) {
  const auto j = bs::gltf_test::unpack(bs::gltf_test::read_bytes(p)).json;
  return j.contains("animations") && j["animations"].size() == 1 && j["animations"][0]["name"] == "story";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: gltf_story_sample OUT_DIR\n");
    return 2;
  }
  using namespace bs;
  const std::filesystem::path dir = argv[1];
  const auto hand = gltf_test::make_hand_story();
  if (auto ok = export_scene_glb(dir / "story_hand.glb", hand->doc, hand->geometry()); !ok) {
    std::fprintf(stderr, "%s\n", ok.error().c_str());
    return 1;
  }
  Editor ed;
  gltf_test::build_editor_story(ed);
  if (auto ok = ed.export_gltf((dir / "story_editor.glb").string()); !ok) {
    std::fprintf(stderr, "%s\n", ok.error().c_str());
    return 1;
  }
  for (const char* name : {"story_hand.glb", "story_editor.glb"})
    if (!has_story(dir / name)) {
      std::fprintf(stderr, "CHECK failed: %s holds no \"story\" animation\n", name);
      return 1;
    }
  std::printf("wrote %s/story_hand.glb and story_editor.glb\n", dir.c_str());
  return 0;
}
