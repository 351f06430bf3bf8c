// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Handle.h"

namespace penumbra {

struct EntityTag;
// An entity of a HierarchyContext; the generation makes handles of destroyed entities stale.
using Entity = Handle<EntityTag>;

} // namespace penumbra
