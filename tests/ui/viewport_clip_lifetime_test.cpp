// The viewport never reads a clip after the document let go of it. Document::ReplaceTakes frees
// the old takes before it emits displayedClipChanged, and Viewport::OnClipChanged once compared
// the new rig with the old clip through its stale pointer (a use-after-free a TSan run of test_ui
// caught once the old clip's memory had been reused).
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <new>

#include "tests/ui/test_support.h"
#include "ui/controllers/viewport_binding.h"
#include "ui/document/document.h"
#include "ui/views/viewport.h"

#if defined(__SANITIZE_ADDRESS__)
#define CHOROS_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CHOROS_TEST_ASAN 1
#endif
#endif
#ifdef CHOROS_TEST_ASAN
#include <sanitizer/asan_interface.h>
#endif

namespace choros::ui {
namespace {

// A clip whose last owner leaves garbage behind instead of freeing it: the destroyed object's
// bytes are overwritten (so a stale read sees a skeleton of no joints, in any build) and, under
// ASan, poisoned (so the read is reported where it happens).
class PoisonedOnRelease {
 public:
  explicit PoisonedOnRelease(Clip clip) {
    Clip* object = new (storage_) Clip(std::move(clip));
    clip_ = std::shared_ptr<const Clip>(object, [this](const Clip* released) {
      released->~Clip();
      std::memset(storage_, 0xA5, sizeof(storage_));
#ifdef CHOROS_TEST_ASAN
      ASAN_POISON_MEMORY_REGION(storage_, sizeof(storage_));
#endif
      released_ = true;
    });
  }
  PoisonedOnRelease(const PoisonedOnRelease&) = delete;
  PoisonedOnRelease& operator=(const PoisonedOnRelease&) = delete;
  ~PoisonedOnRelease() {
#ifdef CHOROS_TEST_ASAN
    ASAN_UNPOISON_MEMORY_REGION(storage_, sizeof(storage_));
#endif
  }
  // Hands over the only reference.
  std::shared_ptr<const Clip> Take() { return std::move(clip_); }
  [[nodiscard]] bool released() const { return released_; }

 private:
  alignas(Clip) unsigned char storage_[sizeof(Clip)];
  std::shared_ptr<const Clip> clip_;
  bool released_ = false;
};

TEST(ViewportClipLifetime, ReplacingTheTakesNeverReadsTheFreedClip) {
  Document document;
  ViewportBinding source(&document);
  Viewport viewport(&source);
  source.Connect(&viewport);
  viewport.resize(640, 480);
  PoisonedOnRelease first(Clip(*test::MakeSwingClip(90)));
  document.ResetTakes(Take{QString(), first.Take()});
  // The user's own view of the dancer: a new take of the same rig keeps it.
  viewport.ApplyPreset(CameraPreset::kFront);
  ASSERT_FALSE(viewport.DancerOutOfView());
  const float yaw = viewport.camera().yaw_deg();
  const float pitch = viewport.camera().pitch_deg();

  document.ResetTakes(Take{QString(), test::MakeSwingClip(90)});
  ASSERT_TRUE(first.released()) << "the document should have been the first clip's only owner";
  EXPECT_EQ(viewport.camera().yaw_deg(), yaw) << "the same rig was taken for a new one";
  EXPECT_EQ(viewport.camera().pitch_deg(), pitch);
  EXPECT_EQ(viewport.HudLines().value(2), QStringLiteral("Frame 0 / 90"));

  document.ClearTakes();
  EXPECT_TRUE(viewport.HudLines().isEmpty());
}

}  // namespace
}  // namespace choros::ui
