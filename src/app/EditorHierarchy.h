// SPDX-License-Identifier: MIT
#pragma once
#include "app/EditorState.h"
#include "penumbra/hierarchy/Entity.h"

namespace penumbra {

class EditorCommands;

// The "Hierarchy" window: the entity tree with create, duplicate and delete buttons. A click
// selects; dragging a node onto another re-parents it, onto the area below the tree makes it a
// root. Changes wait until the tree is drawn, because they invalidate the children spans it walks.
class EditorHierarchy {
public:
    void draw(const EditorRect& rect, EditorCommands& commands);

private:
    void node(EditorCommands& commands, Entity e);
    void dropTarget(Entity parent);

    Entity mDragged;    // dropped this frame ...
    Entity mDropParent; // ... onto this (null: root)
    bool mDropped = false;
    Entity mRevealed; // the selection whose ancestors were last opened
};

} // namespace penumbra
