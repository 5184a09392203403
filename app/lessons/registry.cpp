// registry: the one table of lessons (see lesson.hpp). A new lesson is a new file and one row here.
#include "lessons/lesson.hpp"

#include <algorithm>
#include <array>
#include <string>

namespace skewlab::lessons {

// Each is defined in its own file, app/lessons/NAME.cpp.
extern const LessonModel kSceneLesson;
extern const LessonModel kFactorChainLesson;
extern const LessonModel kPolarLesson;
extern const LessonModel kSnuggleLesson;
extern const LessonModel kStoryLesson;

namespace {
const std::array<const LessonModel*, 5> kLessons = {
    &kSceneLesson,
    &kFactorChainLesson,
    &kPolarLesson,
    &kSnuggleLesson,
    &kStoryLesson,
};
}  // namespace

std::span<const LessonModel* const> allLessons() { return kLessons; }

const LessonModel* findLesson(std::string_view id) {
  for (const LessonModel* l : kLessons)
    if (l->id == id) return l;
  return nullptr;
}

const LessonModel& currentLesson(const Workspace& w) {
  const LessonModel* l = findLesson(w.lesson);
  return l != nullptr ? *l : *kLessons.front();
}

bool openLesson(Workspace& w, std::string_view id) {
  if (findLesson(id) == nullptr) return false;
  if (w.lesson != id) {
    w.lesson = std::string(id);
    w.lessonTabRequested = true;
  }
  return true;
}

LessonView describeCurrentView(const Workspace& w) {
  const Hierarchy& h = w.scene.hierarchy;
  const bool selection = w.selection.valid && w.selected >= 0 && w.selected < h.size() &&
                         static_cast<std::size_t>(w.selected) < w.world.world.size();
  if (selection) {
    LessonView view = currentLesson(w).describeView(w);
    if (!view.panels.empty()) return view;
  }
  return describeSceneView(w);
}

const LessonModel* playableLesson() {
  for (const LessonModel* l : kLessons)
    if (l->playPause != nullptr) return l;
  return nullptr;
}

void advanceLessons(Workspace& w, float dtSeconds) {
  for (const LessonModel* l : kLessons)
    if (l->advance != nullptr) l->advance(w, dtSeconds);
}

std::string lessonIdsJoined(std::string_view separator) {
  std::string out;
  for (const LessonModel* l : kLessons) out += (out.empty() ? "" : std::string(separator)) + std::string(l->id);
  return out;
}

float lessonDuration(const LessonModel& lesson, const Workspace& w) {
  return lesson.motion.duration != nullptr ? std::max(0.0f, lesson.motion.duration(w)) : 0.0f;
}

}  // namespace skewlab::lessons
