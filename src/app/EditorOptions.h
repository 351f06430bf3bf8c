// SPDX-License-Identifier: MIT
#pragma once
#include "app/EditorState.h"
#include "penumbra/core/ParameterRegistry.h"

namespace penumbra {

class EditorCommands;

// The "Rendering options" window: a widget for every registered parameter, grouped by the key's
// prefix ("shadow.", "post.", ...). A change marks the scene dirty (settings are saved with it).
class EditorOptions {
public:
    explicit EditorOptions(ParameterRegistry& registry) : mRegistry(registry) {}
    void draw(const EditorRect& rect, EditorCommands& commands);

private:
    bool parameterWidget(const Param& p);

    ParameterRegistry& mRegistry;
};

} // namespace penumbra
