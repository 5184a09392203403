#pragma once
// handout: a lesson as one self-contained folder a teacher can hand out: index.html with each
// step's heading, narration (real text: selectable, searchable, read by screen readers), a still
// picture (PNG) and the step's animation (GIF), all linked relatively, so it works opened from disk
// or served by any static server.
//
// It does: render the pictures and animations a lesson gives it (HeadlessRenderer), write the
// page(s) and images through temp file + rename, and link the pages of several languages to each
// other (a language switch) when more than one is given.
// It does NOT: know any lesson. A lesson fills HandoutPage (render_command.cpp does it for
// factor-chain with FrameDescs; gui/story_frames.cpp for the story, drawing its presenter frames
// through a HandoutImageWriter), and the words come from the catalogue through whoever fills it.
#include "headless/headless_renderer.hpp"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace skewlab::headless {

/// One step of a lesson as the handout shows it.
struct HandoutStep {
  std::string title;         // the step's heading (without "Step N of M", which the page adds)
  std::string narration;     // plain text; blank lines separate paragraphs
  std::string pictureAlt;    // alt text of the still picture
  std::string animationAlt;  // alt text of the animation
  std::vector<render::FrameDesc> picture;                 // the still: panels side by side
  std::vector<std::vector<render::FrameDesc>> animation;  // the step's frames; empty: no GIF
  bool animated = false;  // a GIF the page's HandoutImageWriter draws itself (then `animation` stays empty)
};

/// The handout in one language.
struct HandoutPage {
  std::string language;      // BCP 47 tag, also the image folder's name: "en" or "zh"
  std::string languageName;  // the switch's link text, in that language: "English", "中文"
  std::string title;         // <title> and <h1>
  std::string intro;         // paragraph under the title
  std::string stepHeading;   // printf format with %1$s step number, %2$s step count, %3$s title
  std::string animationCaption;  // caption under each animation
  std::string languageSwitchLabel;  // aria-label of the switch
  std::vector<HandoutStep> steps;
};

/// A page in the catalogue's current language: its tag (`language`), the switch's name and label,
/// the step heading and the animation caption filled in; title, intro and steps left to the lesson.
HandoutPage catalogueHandoutPage(const std::string& language);

/// A handout's step animations are short: slower than a sequence's 30 fps, so a student can follow
/// them (the factor chain's 61 frames: 13 per step, about 1 s each). `--fps` overrides it.
inline constexpr int kHandoutFps = 12;

struct HandoutOptions {
  int width = 640, height = 360;      // pixels of every picture and animation
  encode::EncodeOptions animation{};  // fps and loop count of the GIFs
};

/// The page of `pages[index]` as HTML (links to its siblings when there are several); images carry
/// their size (`imageWidth` x `imageHeight`) so the page lays out before they load.
std::string handoutHtml(const std::vector<HandoutPage>& pages, std::size_t index, int imageWidth, int imageHeight);

/// File names inside the handout folder: the first page is index.html, page i>0 index.<lang>.html;
/// step s (1-based) of language L is L/step-s.png and L/step-s.gif.
std::string handoutPageName(const std::vector<HandoutPage>& pages, std::size_t index);
std::string handoutImageName(const HandoutPage& page, std::size_t step, const char* extension);

/// Writes the whole folder (created if missing). `files` lists what was written.
HeadlessResult writeHandout(HeadlessRenderer& renderer, const std::vector<HandoutPage>& pages,
                            const std::filesystem::path& directory, const HandoutOptions& options = {});

/// Draws step `step` (0-based) of `page` itself: its still to `picture` (PNG) and, when the step has
/// an animation (`animated`), its GIF to `animation`, options.width x options.height. For lessons
/// whose frames another host draws (the story's presenter frames, gui/story_frames.cpp).
using HandoutImageWriter = std::function<HeadlessResult(const HandoutPage& page, std::size_t step,
                                                        const std::filesystem::path& picture,
                                                        const std::filesystem::path& animation)>;

/// The same folder, its images drawn by `images` instead of a HeadlessRenderer.
HeadlessResult writeHandout(const HandoutImageWriter& images, const std::vector<HandoutPage>& pages,
                            const std::filesystem::path& directory, const HandoutOptions& options = {});

}  // namespace skewlab::headless
