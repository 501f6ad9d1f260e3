#pragma once
// The lever registry: every setting of `cornrow render`, `cornrow bench` and `cornrow-view`,
// each declared once (registry.cpp), in the order help lists them.

#include "levers/lever.h"

#include <string>
#include <vector>

namespace cornrow::levers {

const std::vector<Lever>& registry();

// The lever `name` of `command` (bench's plural spellings included), or null.
const Lever* findLever(Command command, const std::string& name);
// The same, for a name the code knows exists: throws InternalError otherwise.
const Lever& lever(Command command, const std::string& name);

// The modes `command` takes, as the registry's --mode declares them, in its order.
std::vector<Mode> modesOf(Command command);

// A value's name, as its lever writes it ("dvr", "preintegrated").
std::string nameOf(core::Compositing compositing);
std::string nameOf(core::Classification classification);
std::string nameOf(core::Filter filter);

}  // namespace cornrow::levers
