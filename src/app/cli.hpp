#pragma once
// The command line of `biosketch`. Parsing is separate from running so it can be tested.
#include <expected>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

namespace bs::app {

struct Options {
  bool help = false;
  bool version = false;
  bool bench = false;
  std::vector<std::string> bench_args;  // everything after `bench`
  bool headless = false;                // EGL surfaceless, no window, no display needed
  std::optional<glm::ivec2> window;     // --window WxH: windowed instead of fullscreen
  std::string replay;                   // --replay TRACE
  std::string record;                   // --record TRACE
  std::string screenshot;               // --screenshot PNG: the frame after the replay ends
  std::string frames;                   // --frames DIR: the frames of the replay
  int frame_rate = 30;                  // --fps N: frames written per simulated second
  std::string export_gltf;              // --export-gltf OUT.glb, after the replay ends
  std::string scene;                    // --scene FILE: a scene file loaded at the start
  std::optional<double> play_seconds;   // --play SECONDS: play the story that long (after the replay)
  double play_from = 0.0;               // --play-from SECONDS: where the played story starts
  unsigned threads = 0;                 // --threads N: worker threads (0: one per core, at least 2)
  std::string story_digest;             // --story-digest FILE: a hash of the story's states each second
  bool verbose = false;
};

// On error the message is ready to print (it names the option and what is wrong).
std::expected<Options, std::string> parse_cli(const std::vector<std::string>& args);
std::string usage_text();

}  // namespace bs::app
