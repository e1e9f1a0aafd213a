#include "dualarm/trajectory_io.h"

#include <catch2/catch.hpp>
