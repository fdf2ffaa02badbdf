#include "trajan/io/trajectory_csv.h"
#include <catch2/catch.hpp>
