// The viewer's keys, in one table: the window's key callback, --help and the script's `key NAME`
// all read it, so a scripted key press is the same press a user makes.
#pragma once

#include <optional>
#include <span>
#include <string>

#include "controls.hpp"

namespace facet::view {

// What a key does besides the Controls' actions.
enum class Command { Control, Screenshot, Help, Quit };

struct Binding {
  int key;           // GLFW_KEY_*
  const char* name;  // the script's name for it, and how --help shows it
  Command command;
  Action action;  // when command == Control
  const char* help;
};

std::span<const Binding> bindings();
const Binding* bindingForKey(int glfwKey);
const Binding* bindingNamed(const std::string& name);
// The controls as --help prints them.
std::string controlsHelp();

}  // namespace facet::view
