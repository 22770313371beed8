// What show, export and render share: a configuration file and the component catalog.
#pragma once

#include <string>

#include "d2k/model/components.h"
#include "d2k/model/configuration.h"
#include "d2k/model/mechanism.h"
#include "options.h"

namespace d2k::cli {

struct RobotInput {
  Configuration config;
  ComponentDB components;
  Mechanism mechanism;
};

// reads positional[0] as a configuration (a file, or RUN#N: design N of a synth run), the catalog (--components or the bundled one), and
// instantiates the robot
// @throws InputError for bad files, UsageError when no configuration is named
RobotInput load_robot(const Options& o);

// the bundled catalog, components/d2k.db in the data folder
std::string default_components_path();

}  // namespace d2k::cli
