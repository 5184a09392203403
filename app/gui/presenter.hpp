#pragma once
// presenter: the story lesson projected. F5 (or `skewlab app --story [--step N]`) starts it: the
// central view over the whole width, a band under it with the step's title, its narration, "step
// k of n" and the step's one live slider; every other panel hidden. → / Space / PageDown go on,
// ← / PageUp go back (what presenter clickers send), Esc or F5 leave. The step's animation plays
// by itself and loops (app/lessons/story.cpp).
// It does NOT hold the steps (lessons/story.hpp) or draw the view itself (frame_loop's drawCentralView).
#include "gui/app_state.hpp"
#include "render/imgui_layer.hpp"
#include "render/renderer.hpp"

namespace skewlab::gui {

/// Opens the story lesson in presenter mode at its current step.
void startPresenting(AppState& state);
/// Back to the app's panels, the story tab open.
void stopPresenting(AppState& state);

/// One presenter frame of width x height pixels: keys, the step's animation, view and band.
void drawPresenterFrame(AppState& state, render::Renderer& renderer, const render::OverlayFonts& fonts, int width, int height,
                        float dtSeconds);

/// The band's height for a framebuffer `height` pixels high (the view gets the rest).
float presenterBandHeight(int height);

}  // namespace skewlab::gui
