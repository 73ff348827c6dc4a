// BVH reader: any bytes give a clip or a located error, never a crash, hang or huge allocation.
// A clip the reader accepts is valid, and when the writer takes it, its text reads back with the
// same skeleton and frame count.
#include <cstdint>
#include <string>

#include "core/io/bvh_reader.h"
#include "core/io/bvh_writer.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  using namespace choros;
  Result<BvhReadResult> read = ParseBvh(fuzz::AsText(data, size), "fuzz.bvh");
  if (!read) {
    if (read.error().message.empty()) fuzz::Fail("an error without a message");
    return 0;
  }
  const Clip& clip = read->clip;
  if (Status valid = clip.Validate(); !valid) {
    fuzz::Fail("the reader returned an invalid clip: " + valid.error().Format());
  }
  Result<std::string> text = FormatBvh(clip);
  if (!text) return 0;  // outside the writer's profile: refused with a message, which is fine
  Result<BvhReadResult> again = ParseBvh(*text, "written.bvh");
  if (!again) fuzz::Fail("written BVH does not read back: " + again.error().Format());
  if (again->clip.frame_count() != clip.frame_count() ||
      again->clip.skeleton.joint_count() != clip.skeleton.joint_count()) {
    fuzz::Fail("written BVH reads back with another shape");
  }
  return 0;
}
