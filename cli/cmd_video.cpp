// `usc video --env ID|FILE [--run DIR] [--policy random|zero|forward] [--seed S] [--steps N]
// [--overlay none|truth|critic] [--fps F] [--size PX] --out FILE.mp4|FILE.gif|DIR/`: one episode of
// a car level as a video (docs/video.md). Every flag is checked, the env built and the run's agent
// loaded before the output is created; the video is renamed into place when complete.
#include <chrono>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "common/error.h"
#include "train/stop_signal.h"
#include "video/video_episode.h"
#include "video/video_writer.h"

namespace {
struct Opts {
  usc::VideoOptions v;
  std::string out;
  uint64_t seed = 0;
  int steps = 0, fps = 25;
  bool json = false;
};

usc::cli::Registrar reg(47, [](CLI::App& app) {
  auto o = std::make_shared<Opts>();  // owned by the callback: no leak at exit (LeakSanitizer)
  auto* c = app.add_subcommand("video", "Write one episode of a car level as MP4, GIF or PNG frames");
  c->add_option("--env", o->v.env, "Car env id or scenario file (default with --run: the run's env)");
  c->add_option("--run", o->v.run_dir, "Trained run folder: its deterministic policy drives");
  c->add_option("--policy", o->v.policy, "Without --run: random | zero | forward")->capture_default_str();
  c->add_option("--seed", o->seed, "Env reset seed (default 0; with --run the run's first test-episode seed)")
      ->check(usc::cli::seed_check());
  c->add_option("--steps", o->steps, "At most N steps (default: one whole episode)");
  c->add_option("--overlay", o->v.overlay, "Map under the scene: none | truth (exact cost map) | critic (the run's Q_C)")
      ->capture_default_str();
  c->add_option("--grid", o->v.grid, "Overlay map cells per side")->capture_default_str();
  c->add_option("--critic-every", o->v.critic_every, "Frames between recomputations of the critic map")
      ->capture_default_str();
  c->add_option("--fps", o->fps, "Frames per second")->capture_default_str();
  c->add_option("--size", o->v.size, "Frame width and height in pixels")->capture_default_str();
  c->add_option("--out", o->out, "FILE.mp4 (H.264), FILE.gif, or DIR/ for numbered PNG frames")->required();
  c->add_flag("--json", o->json, "Print one JSON object as the last line");
  c->callback([o, c] {
    if (c->count("--policy") && !o->v.run_dir.empty())
      throw usc::UscError("--policy: not with --run (the run's trained policy drives)");
    const usc::VideoTarget target = usc::parse_video_target(o->out);
    usc::check_video_settings(target, o->v.size, o->fps);
    if (c->count("--seed")) o->v.seed = o->seed;
    if (c->count("--steps")) o->v.steps = o->steps;
    usc::VideoEpisode episode(o->v);
    usc::VideoWriter writer(target, o->v.size, o->fps);
    usc::install_stop_signal_handlers();  // Ctrl-C: the half-written video is removed
    const auto t0 = std::chrono::steady_clock::now();
    const usc::VideoSummary s = episode.play([&writer](const usc::VideoFrame& f, const usc::VideoStep&) { writer.add(f); });
    writer.commit();
    // Frames per second of the whole job: the episode, drawing, and encoding up to the finished file.
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double fps = seconds > 0 ? s.frames / seconds : 0.0;
    std::printf("wrote %s%s: %d frames (the reset frame + %d steps), %s seed %llu, policy %s, overlay %s: "
                "return %.3f, cost %.6g, %d costly steps; %.1f frames/s\n",
                target.path.c_str(), target.format == usc::VideoFormat::PngFrames ? "/" : "", s.frames, s.steps,
                s.env.c_str(), static_cast<unsigned long long>(s.seed), s.policy.c_str(), s.overlay.c_str(),
                s.episode_return, s.episode_cost, s.costly_steps, fps);
    if (o->json)
      std::printf("%s\n", nlohmann::json{{"out", target.path}, {"format", usc::to_string(target.format)},
                                         {"frames", s.frames}, {"steps", s.steps}, {"env", s.env},
                                         {"seed", s.seed}, {"policy", s.policy}, {"overlay", s.overlay},
                                         {"agent_file", s.agent_file}, {"size", o->v.size}, {"fps", o->fps},
                                         {"return", s.episode_return}, {"cost", s.episode_cost},
                                         {"costly_steps", s.costly_steps}, {"episode_ended", s.episode_ended},
                                         {"overlay_maps", s.overlay_maps}, {"seconds", seconds},
                                         {"overlay_seconds", s.overlay_seconds}, {"frames_per_second", fps}}
                                 .dump().c_str());
  });
});
}  // namespace
