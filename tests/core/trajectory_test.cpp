#include "dualarm/trajectory.h"

#include <catch2/catch.hpp>
