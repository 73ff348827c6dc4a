// Project (.choros) reader: any bytes give a project or an error naming the file, never a crash or
// an uncaught exception (nlohmann::json throws on type and range errors). A project it accepts
// serialises to text that reads back and serialises to the same text.
#include <cstdint>
#include <string>

#include "core/project/project.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  using namespace choros;
  const std::string dir = "/fuzz/projects";
  Result<Project> project = ParseProject(fuzz::AsText(data, size), "fuzz.choros", dir);
  if (!project) {
    if (project.error().message.empty()) fuzz::Fail("an error without a message");
    return 0;
  }
  const std::string text = SerializeProject(*project, dir);
  Result<Project> again = ParseProject(text, "saved.choros", dir);
  if (!again) fuzz::Fail("a saved project does not read back: " + again.error().Format());
  if (SerializeProject(*again, dir) != text) fuzz::Fail("saving a re-read project changes it");
  return 0;
}
