#pragma once
// DisplaySettings: what the views show (the Display panel, the View menu and the UV view's toolbar edit them).

namespace studio {

struct DisplaySettings {
  float mask_opacity = 0.65f; // [0, 1] region-colour overlay
  bool wireframe = false;     // triangle edges in the 3D view
  bool show_markers = true;   // marker dots in both views
  bool uv_wireframe = true;   // UV layout edges in the UV view
  bool marker_cells = false;  // the markers' Voronoi cells in the UV view, coloured by m_k(q) of the brush region
  bool residual_heat = false; // marker dots coloured by |S w - t| of the current frame instead of their regions
  float heat_max_mm = 0.0f;   // residual shown at full heat (mm); 0 = automatic (the frame's 95th percentile)
  bool side_by_side = false;  // the 3D view split: global solve (left) | localized solve (right), one camera
  // The marker tool: click-drag a marker dot in the UV view moves its UV. Off (the default), a stroke that starts on
  // a marker paints; Shift+drag moves the marker either way.
  bool drag_markers = false;
};

} // namespace studio
