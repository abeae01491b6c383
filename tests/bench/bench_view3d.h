#pragma once

//! Prints the 3D view's frame time: ms per 800x600 frame (scene from FK with ghosts, bowls,
//! mouth and a 200-point tip path, depth sort, QPainter raster) as median, p99 and worst.
//! Needs spoonbot::ui; creates an offscreen QApplication if none exists.
void benchView3d();
