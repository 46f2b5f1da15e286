// demo_script.hpp: `twinlight demo --script "..."`: what a person does at the window, as text, so
// a test under Xvfb drives the real window, keys' and panel's code paths included. Commands are
// separated by ';' or newlines and run at the start of a frame, before it is planned:
//   wait N                        let N frames pass
//   backend modern|legacy|tab     what Tab does
//   rig 1..4                      what keys 1-4 do (blends over kRigBlendSeconds of script time)
//   axis light|dark AXIS R G B I  what the panel's colour and intensity widgets do (AXIS: +x ..)
//   toggle NAME on|off            what the panel's checkboxes do (DemoState::toggles)
//   fly RIGHT UP FORWARD          move the camera, metres
//   panel on|off                  show or hide the panel
//   shot FILE.png                 the window's back buffer after this frame, to a PNG
//   quit
// The script ends the demo when it runs out. Script time advances 1/30 s a frame.
#pragma once

#include <string>
#include <vector>

#include "core/base/error.hpp"
#include "platforms/apps/demo/demo_state.hpp"

namespace twinlight::demo {

struct ScriptStep {
  std::string command;            // the first word
  std::vector<std::string> args;  // the rest
};

core::Result<std::vector<ScriptStep>> parse_script(const std::string& text);

// Applies a step that only edits DemoState (rig, axis, toggle, fly); false when the step is one
// the window handles (wait, backend, panel, shot, quit).
bool apply_state_step(const ScriptStep& step, DemoState& state, double now_s);

}  // namespace twinlight::demo
