#include "trajan/io/problem_yaml.h"
#include <catch2/catch.hpp>
