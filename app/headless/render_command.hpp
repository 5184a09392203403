#pragma once
// `skewlab render`: frames rendered headlessly (OSMesa) to PNG, a numbered PNG sequence, an
// animated GIF, an MP4 or a handout page, for slides and docs.
// It does: parse and validate the render flags (one parser, one validator), pick the frame source
// (the scene, a sweep of it, or a lesson of the registry, the story included), evaluate through
// core and the lesson models, and hand FrameDescs to HeadlessRenderer, the encoders and the
// handout writer. A lesson whose frames another host draws (the story: presenter mode, app/gui)
// is passed in as a HostedLessonFrames row and gets the same validated request.
// It does NOT draw (app/render) or own the GL context details (headless_renderer).
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace skewlab::headless {

/// A validated `skewlab render` request.
struct RenderRequest {
  std::string sceneSpec = "abc";
  std::optional<std::string> mode;  // unset: the scene file's "policy", else chain
  std::vector<std::string> compare;
  std::optional<std::string> ghost;
  std::vector<std::string> sets;
  std::optional<std::string> sweep;
  std::optional<std::string> lesson;  // a lesson registry id (--story: "story")
  std::optional<std::string> node;    // --node (lessons): the node shown
  std::optional<int> frames;          // --frames N
  std::optional<double> at;           // --at T: one frame at lesson time T
  std::optional<int> step;            // --step N (1-based; lessons drawn by another host)
  int width = 1280;
  int height = 720;
  bool sizeGiven = false;
  std::optional<std::string> outDir;
  std::optional<std::string> output;
  std::optional<std::string> html;
  std::vector<std::string> languages;  // --lang tags, resolved (never empty after validation)
  std::optional<int> fps;
  std::optional<int> loop;
  bool pingpong = false;
  bool quiet = false;
  std::vector<std::string> given;  // the flags as typed, in order ("--mode", ...)
};

/// A lesson whose frames another host draws. `run` writes the request's output and returns the
/// exit code (errors thrown as cli::UsageError / cli::InputError).
struct HostedLessonFrames {
  std::string_view lessonId;
  int (*stepCount)();                     // --step N takes 1 .. stepCount()
  int (*run)(const RenderRequest& request);
  int stillWidth, stillHeight;            // default --size of PNG stills
  int animationWidth, animationHeight;    // default --size of GIF, MP4 and handout images
};

/// Runs `skewlab render ARGS` with the lessons `hosted` draws, and returns the exit code
/// (usage errors are thrown as cli::UsageError). --help prints the help generated from the flags.
int runRenderCommand(std::vector<std::string> args, std::span<const HostedLessonFrames> hosted = {});

}  // namespace skewlab::headless
