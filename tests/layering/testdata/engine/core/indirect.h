#pragma once
#include "engine/sim/world.h"
#include <btBulletDynamicsCommon.h>
#include <hdf5.h>
