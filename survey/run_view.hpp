// The work of one view: every method of the plan rendered (ids and depth only), its visible
// triangles and covered pixels, and with plan.check the check's pixel classes against one
// ray-cast reference frame per view.
#pragma once

#include <sightline/renderer.hpp>

#include "survey/survey_plan.hpp"
#include "survey/view_record.hpp"
#include "survey/view_set.hpp"

namespace sightline::survey {

// The record of `view`. `threads` is RenderOptions::threads of every frame (the survey runs one
// view per thread, so 1). A view that cannot run (its camera line failed, or the engine refused
// the camera or the memory budget) becomes an error record; anything else the engine throws (a
// bug, out of memory) propagates. Thread-safe: the renderer is shared, nothing else is.
ViewRecord run_view(const Renderer& renderer, const SurveyPlan& plan, const ViewSpec& view, int threads = 1);

}  // namespace sightline::survey
