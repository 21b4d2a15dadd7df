#include "bindings.hpp"

#include <GLFW/glfw3.h>

namespace facet::view {
namespace {

constexpr Binding kBindings[] = {
    {GLFW_KEY_F, "f", Command::Control, Action::MethodFlat, "flat shading for every object"},
    {GLFW_KEY_G, "g", Command::Control, Action::MethodGouraud, "Gouraud shading"},
    {GLFW_KEY_P, "p", Command::Control, Action::MethodPhong, "Phong shading"},
    {GLFW_KEY_0, "0", Command::Control, Action::MethodScene,
     "each object's own method (the scene's)"},
    {GLFW_KEY_M, "m", Command::Control, Action::CycleMoveTarget,
     "what the mouse and arrows move: camera -> light -> object"},
    {GLFW_KEY_A, "a", Command::Control, Action::CycleAttachment,
     "attach the selected light to: world -> camera -> selected object (it stays put)"},
    {GLFW_KEY_TAB, "tab", Command::Control, Action::NextObject, "select the next object"},
    {GLFW_KEY_L, "l", Command::Control, Action::NextLight, "select the next light"},
    {GLFW_KEY_B, "b", Command::Control, Action::ToggleCulling,
     "back-face culling on every object / as in the scene"},
    {GLFW_KEY_T, "t", Command::Control, Action::ToggleTwoSided,
     "two-sided lighting on every object / as in the scene"},
    {GLFW_KEY_X, "x", Command::Control, Action::ToggleTranslucent,
     "the selected object translucent (alpha 0.5) / as in the scene"},
    {GLFW_KEY_EQUAL, "=", Command::Control, Action::TessellationUp,
     "finer tessellation (every procedural shape x2)"},
    {GLFW_KEY_KP_ADD, "kp+", Command::Control, Action::TessellationUp, "the same"},
    {GLFW_KEY_MINUS, "-", Command::Control, Action::TessellationDown, "coarser tessellation (/2)"},
    {GLFW_KEY_KP_SUBTRACT, "kp-", Command::Control, Action::TessellationDown, "the same"},
    {GLFW_KEY_RIGHT_BRACKET, "]", Command::Control, Action::ShininessUp,
     "the selected object's shininess x2"},
    {GLFW_KEY_LEFT_BRACKET, "[", Command::Control, Action::ShininessDown, "its shininess /2"},
    {GLFW_KEY_LEFT, "left", Command::Control, Action::StepLeft, "a 10-degree step of a drag"},
    {GLFW_KEY_RIGHT, "right", Command::Control, Action::StepRight, "the same"},
    {GLFW_KEY_UP, "up", Command::Control, Action::StepUp, "the same"},
    {GLFW_KEY_DOWN, "down", Command::Control, Action::StepDown, "the same"},
    {GLFW_KEY_PAGE_UP, "pageup", Command::Control, Action::Nearer,
     "nearer (as the wheel): camera zoom; light towards the camera's target; object towards the "
     "camera"},
    {GLFW_KEY_PAGE_DOWN, "pagedown", Command::Control, Action::Farther, "farther"},
    {GLFW_KEY_R, "r", Command::Control, Action::Reset, "reset everything to the scene file"},
    {GLFW_KEY_S, "s", Command::Screenshot, Action::Reset,
     "screenshot: facet_view-N.png (what was presented) and facet_view-N.json (its scene)"},
    {GLFW_KEY_H, "h", Command::Help, Action::Reset, "print these controls"},
    {GLFW_KEY_ESCAPE, "escape", Command::Quit, Action::Reset, "quit (also q)"},
    {GLFW_KEY_Q, "q", Command::Quit, Action::Reset, "quit"},
};

}  // namespace

std::span<const Binding> bindings() {
  return kBindings;
}

const Binding* bindingForKey(int glfwKey) {
  for (const Binding& binding : kBindings)
    if (binding.key == glfwKey) return &binding;
  return nullptr;
}

const Binding* bindingNamed(const std::string& name) {
  for (const Binding& binding : kBindings)
    if (name == binding.name) return &binding;
  return nullptr;
}

std::string controlsHelp() {
  std::string text =
      "controls:\n"
      "  left drag          orbit the camera / swing the light round the camera's target /\n"
      "                     turn the object (whichever `m` selects)\n"
      "  right drag         move it in the view plane\n"
      "  wheel              nearer / farther\n";
  for (const Binding& binding : kBindings) {
    std::string key = binding.name;
    key.resize(std::max<std::size_t>(key.size(), 19), ' ');
    text += "  " + key + binding.help + "\n";
  }
  return text;
}

}  // namespace facet::view
