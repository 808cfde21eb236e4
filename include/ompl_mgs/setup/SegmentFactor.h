#pragma once
// The valid segment count factor both programs give a query's space (applyValidSegmentCountFactor in
// OmplPlannerSetup.h): in a header of its own, so that the configuration reader needs nothing else.

namespace ompl_mgs
{
    /// The segment factor both programs use unless told otherwise (the benchmark's
    /// valid_segment_count_factor, mgs_plan's --valid-segment-count-factor).
    constexpr unsigned int DEFAULT_VALID_SEGMENT_COUNT_FACTOR = 8;
    /// More than this many sub-steps per segment is no longer a motion-check setting anyone means.
    constexpr unsigned int MAX_VALID_SEGMENT_COUNT_FACTOR = 1000;
}  // namespace ompl_mgs
