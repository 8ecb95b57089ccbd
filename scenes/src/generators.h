// The generators compiled into the scenes library. Add a new one here and in scene_registry.cpp.
#pragma once

#include "rvio/scenes/scene.h"

namespace rvio::scenes {

SceneXml flatScene(const SceneSpec& spec);
SceneXml forestScene(const SceneSpec& spec);
SceneXml indoorScene(const SceneSpec& spec);
SceneXml fogRoomsScene(const SceneSpec& spec);
SceneXml fieldScene(const SceneSpec& spec);

}  // namespace rvio::scenes
