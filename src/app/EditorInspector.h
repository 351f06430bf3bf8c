// SPDX-License-Identifier: MIT
#pragma once
#include "app/EditorState.h"
#include "penumbra/core/SceneDescription.h"
#include "penumbra/hierarchy/Entity.h"

namespace penumbra {

class EditorCommands;

// The "Inspector" window: every field of the selected entity's components, edited live through
// EditorCommands: name, Transform (rotation as Euler XYZ degrees), Render (primitive, material,
// castShadows), Light and Camera; components are added with a button and removed with their
// header's close button. Primitive fields rebuild the mesh when a drag or text edit ends, not on
// every step of it.
class EditorInspector {
public:
    void draw(const EditorRect& rect, EditorCommands& commands);

private:
    void header(EditorCommands& commands, Entity e);
    void transformSection(EditorCommands& commands, Entity e);
    void renderSection(EditorCommands& commands, Entity e);
    void primitiveFields(EditorCommands& commands, Entity e);
    void materialFields(EditorCommands& commands, Entity e);
    void lightSection(EditorCommands& commands, Entity e);
    void cameraSection(EditorCommands& commands, Entity e);
    void addComponentButton(EditorCommands& commands, Entity e);

    // Edit buffers, reloaded from the entity whenever it changes or no edit is in progress.
    Entity mEntity;
    char mName[256] = {};
    bool mNameActive = false;
    char mMaterialName[256] = {};
    bool mMaterialNameActive = false;
    PrimitiveDescription mPrimitive;
    bool mPrimitiveActive = false;
};

} // namespace penumbra
