// libFuzzer target: the MoveIt PlanningScene YAML reader. A scene that reads must also write and read back to
// the same scene (the writer's output is a scene file too).

#include <ompl_mgs/scene/SceneYaml.h>

#include "FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return ompl_mgs_fuzz::roundTrip(data, size, ompl_mgs::parsePlanningScene, ompl_mgs::planningSceneToYaml);
}
