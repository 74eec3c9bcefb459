#include "app/cli.hpp"

#include <cmath>
#include <cstdlib>

#include <charconv>

namespace bs::app {

namespace {

std::optional<int> parse_int(const std::string& s) {
  int v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size()) return std::nullopt;
  return v;
}

std::optional<glm::ivec2> parse_size(const std::string& s) {
  const auto x = s.find('x');
  if (x == std::string::npos) return std::nullopt;
  const auto w = parse_int(s.substr(0, x)), h = parse_int(s.substr(x + 1));
  if (!w || !h || *w < 64 || *h < 64 || *w > 16384 || *h > 16384) return std::nullopt;
  return glm::ivec2{*w, *h};
}

}  // namespace

std::string usage_text() {
  return R"(usage:
  biosketch [options]           run the kiosk (fullscreen)
  biosketch bench [--json] [--runs N] [--filter TEXT] [--list]
                                time the named steps on bundled inputs
options:
  --window WxH        a window of that size instead of fullscreen
  --headless          no window and no display: render offscreen (EGL surfaceless)
  --replay TRACE      feed an input trace (JSON, docs/trace-format.md) on the simulation clock
  --record TRACE      write what this session did as a trace when it ends
  --screenshot PNG    save the frame after the replay ends (then exit)
  --frames DIR        save the frames of the replay as DIR/frame_NNNNN.png
  --fps N             frames saved per simulated second with --frames (default 30)
  --export-gltf GLB   export the scene as binary glTF after the replay ends (with the story's
                      motion as animations)
  --scene FILE        load a scene file (docs/scene-format.md) before the replay
  --play SECONDS      then play the story that long in play mode (with --frames: the frames
                      of the played story only, for a video)
  --play-from SECONDS where the played story starts (default 0)
  --threads N         worker threads for meshing and fillings (default: one per core, at
                      least 2); the results are the same on any number
  --story-digest FILE write a hash of every element's story state at each simulated second
                      (headless; for determinism checks)
  --verbose           more messages
  --help, --version
exit status: 0 success, 1 runtime failure, 2 bad command line or bad input file
)";
}

std::expected<Options, std::string> parse_cli(const std::vector<std::string>& args) {
  Options o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](const char* what) -> std::expected<std::string, std::string> {
      if (i + 1 >= args.size() || args[i + 1].empty())
        return std::unexpected("option " + a + " needs " + what);
      return args[++i];
    };
    if (i == 0 && a == "bench") {
      o.bench = true;
      o.bench_args.assign(args.begin() + 1, args.end());
      return o;
    }
    if (a == "--help" || a == "-h") {
      o.help = true;
    } else if (a == "--version") {
      o.version = true;
    } else if (a == "--headless") {
      o.headless = true;
    } else if (a == "--verbose") {
      o.verbose = true;
    } else if (a == "--window") {
      auto v = value("a size WxH, e.g. 1280x800");
      if (!v) return std::unexpected(v.error());
      o.window = parse_size(*v);
      if (!o.window) return std::unexpected("option --window: '" + *v + "' is not a size WxH between 64 and 16384");
    } else if (a == "--fps") {
      auto v = value("a number of frames per second");
      if (!v) return std::unexpected(v.error());
      auto n = parse_int(*v);
      if (!n || *n < 1 || *n > 60) return std::unexpected("option --fps: '" + *v + "' is not a whole number from 1 to 60");
      o.frame_rate = *n;
    } else if (a == "--play" || a == "--play-from") {
      auto v = value("a number of seconds");
      if (!v) return std::unexpected(v.error());
      char* end = nullptr;
      const double s = std::strtod(v->c_str(), &end);
      if (end == v->c_str() || *end != '\0' || !std::isfinite(s) || s < 0.0 || s > 24 * 3600.0 ||
          (a == "--play" && !(s > 0.0)))
        return std::unexpected("option " + a + ": '" + *v + "' is not a number of seconds" +
                               (a == "--play" ? " above 0" : " from 0") + " up to a day");
      if (a == "--play") o.play_seconds = s;
      else o.play_from = s;
    } else if (a == "--threads") {
      auto v = value("a number of threads");
      if (!v) return std::unexpected(v.error());
      auto n = parse_int(*v);
      if (!n || *n < 1 || *n > 64) return std::unexpected("option --threads: '" + *v + "' is not a whole number from 1 to 64");
      o.threads = unsigned(*n);
    } else if (a == "--scene") {
      auto v = value("a file name");
      if (!v) return std::unexpected(v.error());
      o.scene = *v;
    } else if (a == "--replay" || a == "--record" || a == "--screenshot" || a == "--frames" || a == "--export-gltf" ||
               a == "--story-digest") {
      auto v = value("a file name");
      if (!v) return std::unexpected(v.error());
      (a == "--replay" ? o.replay : a == "--record" ? o.record : a == "--screenshot" ? o.screenshot
                       : a == "--frames" ? o.frames : a == "--export-gltf" ? o.export_gltf : o.story_digest) = *v;
    } else {
      return std::unexpected("unknown option '" + a + "' (see biosketch --help)");
    }
  }
  if ((!o.screenshot.empty() || !o.frames.empty()) && o.replay.empty() && !o.headless)
    return std::unexpected("--screenshot and --frames need --replay or --headless");
  if (o.play_seconds && !o.headless) return std::unexpected("--play needs --headless (it renders the story to --frames)");
  if (!o.story_digest.empty() && !o.headless) return std::unexpected("--story-digest needs --headless");
  return o;
}

}  // namespace bs::app
