// libFuzzer target: the MoveIt MotionPlanRequest YAML reader. A request that reads must also write and read
// back to the same request.

#include <ompl_mgs/scene/RequestYaml.h>

#include "FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return ompl_mgs_fuzz::roundTrip(data, size, ompl_mgs::parseMotionPlanRequest,
                                    ompl_mgs::motionPlanRequestToYaml);
}
