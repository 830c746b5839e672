#pragma once

// Old path, kept until tests/plugin/test_tiny_scene.cpp includes the layer's path instead.
#include "splitbottom/io/chunk_io.hpp"
