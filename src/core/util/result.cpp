#include "core/util/result.h"
// Header-only in practice; this unit keeps the target's source list honest.
