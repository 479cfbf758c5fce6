#include "input/joystick_set.h"

#include <SDL.h>

namespace apex {

JoystickSet::JoystickSet(const std::string& filter) {
  SDL_JoystickUpdate();
  for (int i = 0; i < SDL_NumJoysticks(); ++i) {
    const char* n = SDL_JoystickNameForIndex(i);
    const std::string name = n ? n : "";
    if (!filter.empty() && name.find(filter) == std::string::npos) continue;
    SDL_Joystick* j = SDL_JoystickOpen(i);
    if (!j) continue;
    js_.push_back(j);
    devices_.push_back({name, SDL_JoystickNumAxes(j)});
  }
}

JoystickSet::~JoystickSet() {
  for (SDL_Joystick* j : js_) SDL_JoystickClose(j);
}

std::vector<double> JoystickSet::read_axes() const {
  SDL_JoystickUpdate();
  std::vector<double> a;
  for (SDL_Joystick* j : js_)
    for (int i = 0; i < SDL_JoystickNumAxes(j); ++i) a.push_back(SDL_JoystickGetAxis(j, i));
  return a;
}

}  // namespace apex
