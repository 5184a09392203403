#pragma once
// story_frames: the frames of `skewlab render --lesson story` (or `--story`): one 1920x1080 PNG per
// story step (story_01.png, ...), each the presenter frame of that step (its view, title and
// narration), for handouts; the lesson or one step's motion as a GIF / MP4; the handout page
// (index.html) in each language. The frames are the app's presenter mode run headless
// (runHeadless), so a handout shows what the projector shows; each step's animation is posed at
// its handoutSeconds.
// It does NOT parse or validate the render flags (headless/render_command.cpp does, for every
// source) or know the steps' content (app/lessons/story.cpp).
#include "headless/render_command.hpp"

#include <span>

namespace skewlab::gui {

/// The lessons whose headless frames the app's host draws (the story), for runRenderCommand:
///   --out DIR [--step N]              one PNG per step (story_01.png, ...), 1920x1080
///   --step N --output FILE.png        that step's PNG
///   --output FILE.gif|.mp4 [--fps F] [--frames N]   the whole lesson, N frames per step (3 s), 960x540
///   --step N --output FILE.gif|.mp4 [--fps F]       one loop of that step's motion, 960x540
///   --html DIR [--lang en,zh] [--fps F]  the handout page (headless/handout.hpp), 960x540 images
std::span<const headless::HostedLessonFrames> hostedLessonFrames();

}  // namespace skewlab::gui
