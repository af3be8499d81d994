// The notched tube of meshfrac, as a gmsh .geo script: the same construction
// as source/geometry/notched_tube_mesher.cc (gmsh C++ API), with the same
// parameters, for users who want to look at it in the gmsh GUI. It draws
// the slot's row of cells along the whole tube (Geometry/Mesh/Slot sector =
// whole tube); meshfrac's default, notch only, then moves the vertices of
// that row beyond the notch's ends on their circles (doc/theory.md 2.8).
//
//   gmsh meshes/notched_tube.geo                       (GUI, defaults)
//   gmsh -3 meshes/notched_tube.geo -o tube.msh \
//        -setnumber tube_length 0.2 -setnumber notch_axial_position 0.1
//
// The names after -setnumber are the variables below; each is the meshfrac
// entry named in its comment. Units: m. The tube axis is x (ignition end at
// x = 0), the notch is centred at angle 0 (+y) with flanks z = +-width/2.

DefineConstant[
  outer_diameter = 0.0413,        // Geometry/Outer diameter
  wall_thickness = 0.00089,       // Geometry/Wall thickness
  tube_length = 0.914,            // Geometry/Tube length
  notch_length = 0.0254,          // Geometry/Notch length (0 = no notch)
  notch_depth = 0.00056,          // Geometry/Notch depth
  notch_width = 0.0003,           // Geometry/Notch width
  notch_axial_position = 0.457,   // Geometry/Notch axial position
  cells_through_thickness = 2,    // Geometry/Mesh/Cells through thickness
  cells_across_notch = 1,         // Geometry/Mesh/Cells across notch
  cell_size = 1e-3,               // Geometry/Mesh/Cell size
  far_field_cell_size = 4e-3,     // Geometry/Mesh/Far-field cell size (0 = Cell size)
  grading_ratio = 1.15,           // Geometry/Mesh/Grading ratio
  refined_zone_length = 0.03      // Geometry/Mesh/Refined zone length
];

ro = 0.5 * outer_diameter;
ri = ro - wall_thickness;
coarse = (far_field_cell_size > 0) ? far_field_cell_size : cell_size;
has_notch = (notch_length > 0);

// Cross-section layout (cross_section_layout() in the C++ code).
n = cells_through_thickness;
If (has_notch)
  notch_cells = Round(n * notch_depth / wall_thickness);
  If (notch_cells < 1)
    notch_cells = 1;
  EndIf
  ligament_cells = n - notch_cells;
  If (ligament_cells < 1)
    ligament_cells = 1;
  EndIf
  radii[] = {ri, ro - notch_depth, ro};
  band_cells[] = {ligament_cells, notch_cells};
  slot_width = notch_width;
  slot_cells = cells_across_notch;
Else
  radii[] = {ri, ro};
  band_cells[] = {n};
  slot_width = Min(cell_size, 0.5 * ro);
  slot_cells = 1;
EndIf
mean_radius = 0.5 * (ri + ro);
half_arc = mean_radius * (Pi - Asin(0.5 * slot_width / mean_radius));
half_cells = Ceil(half_arc / cell_size);
If (half_cells < 2)
  half_cells = 2;
EndIf

// Axial cell lengths of a segment that is fine at its start, as
// graded_cell_lengths() in source/geometry/axial_grading.cc. Input:
// seg_length, g_fine, g_coarse, g_ratio, g_zone. Output: cells[] (lengths
// that add up to seg_length).
Macro GradedCells
  cells[] = {};
  position = 0;
  size = g_fine;
  done = 0;
  For step In {0:Ceil(seg_length / g_fine) + 2}
    If (done == 0)
      If (position >= g_zone)
        size = Min(g_coarse, size * g_ratio);
      EndIf
      If (position + 0.5 * size > seg_length && #cells[] > 0)
        done = 1;
      Else
        cells[] += size;
        position += size;
      EndIf
    EndIf
  EndFor
  For i In {0:#cells[]-1}
    cells[i] = cells[i] * seg_length / position;
  EndFor
Return

// Cumulative normalised heights of cells[] (reversed if reverse == 1):
// output heights[], ones[].
Macro LayerHeights
  heights[] = {};
  ones[] = {};
  sum = 0;
  For i In {0:#cells[]-1}
    j = (reverse == 1) ? #cells[] - 1 - i : i;
    sum += cells[j];
    heights[] += sum / position;
    ones[] += 1;
  EndFor
  heights[#heights[]-1] = 1;
Return

// The cross-section at x = 0 (build_cross_section()).
centre = newp;
Point(centre) = {0, 0, 0};
half_w = 0.5 * slot_width;
n_r = #radii[];
For k In {0:n_r-1}
  y = Sqrt(radii[k]^2 - half_w^2);
  p_plus[k] = newp;
  Point(p_plus[k]) = {0, y, half_w};
  p_minus[k] = newp;
  Point(p_minus[k]) = {0, y, -half_w};
  p_pi[k] = newp;
  Point(p_pi[k]) = {0, -radii[k], 0};
EndFor
For k In {0:n_r-1}
  a_slot[k] = newc;
  Circle(a_slot[k]) = {p_minus[k], centre, p_plus[k]};
  a_up[k] = newc;
  Circle(a_up[k]) = {p_plus[k], centre, p_pi[k]};
  a_lo[k] = newc;
  Circle(a_lo[k]) = {p_pi[k], centre, p_minus[k]};
  Transfinite Curve{a_slot[k]} = slot_cells + 1;
  Transfinite Curve{a_up[k], a_lo[k]} = half_cells + 1;
EndFor
section[] = {};
For k In {0:n_r-2}
  l_plus = newc;
  Line(l_plus) = {p_plus[k], p_plus[k+1]};
  l_minus = newc;
  Line(l_minus) = {p_minus[k], p_minus[k+1]};
  l_pi = newc;
  Line(l_pi) = {p_pi[k], p_pi[k+1]};
  Transfinite Curve{l_plus, l_minus, l_pi} = band_cells[k] + 1;
  loop = newll;
  Curve Loop(loop) = {a_slot[k], l_plus, -a_slot[k+1], -l_minus};
  s = news;
  Plane Surface(s) = {loop};
  section[] += s;
  loop = newll;
  Curve Loop(loop) = {a_up[k], l_pi, -a_up[k+1], -l_plus};
  s = news;
  Plane Surface(s) = {loop};
  section[] += s;
  loop = newll;
  Curve Loop(loop) = {a_lo[k], l_minus, -a_lo[k+1], -l_pi};
  s = news;
  Plane Surface(s) = {loop};
  section[] += s;
EndFor
Transfinite Surface{section[]};
Recombine Surface{section[]};

// Axial segments (axial_segments()) and their extrusion.
If (has_notch)
  x_a = notch_axial_position - 0.5 * notch_length;
  x_b = notch_axial_position + 0.5 * notch_length;
Else
  x_a = 0.5 * tube_length;
  x_b = x_a;
EndIf
volumes[] = {};
removed_volume = -1;
removed_surface = -1;
n_segments = has_notch ? 3 : 2;
For segment In {0:n_segments-1}
  g_fine = cell_size;
  If (segment == 0)
    seg_length = x_a;
    g_coarse = coarse; g_ratio = grading_ratio; g_zone = refined_zone_length;
    reverse = 1;
  ElseIf (segment == 1 && has_notch)
    seg_length = x_b - x_a;
    g_coarse = cell_size; g_ratio = 1; g_zone = seg_length;
    reverse = 0;
  Else
    seg_length = tube_length - x_b;
    g_coarse = coarse; g_ratio = grading_ratio; g_zone = refined_zone_length;
    reverse = 0;
  EndIf
  Call GradedCells;
  Call LayerHeights;
  out[] = Extrude {seg_length, 0, 0} {
    Surface{section[]}; Layers{ones[], heights[]}; Recombine;
  };
  // Per source surface: top, volume, and the laterals in the order of its
  // boundary curves.
  For i In {0:#section[]-1}
    section[i] = out[6 * i];
    If (has_notch && segment == 1 && i == 3)
      removed_volume = out[6 * i + 1];
      removed_surface = out[6 * i + 4];
    Else
      volumes[] += out[6 * i + 1];
    EndIf
  EndFor
EndFor

// The notch segment loses its slot block and the slot opening.
If (removed_volume > 0)
  Delete { Volume{removed_volume}; }
  Delete { Surface{removed_surface}; }
EndIf

// Physical groups (the boundary ids of include/meshfrac/geometry/boundary_ids.h).
tol = 1e-9 * outer_diameter;
inner[] = {}; outer[] = {}; notch[] = {}; ignition[] = {}; far[] = {};
boundary[] = CombinedBoundary{ Volume{volumes[]}; };
For i In {0:#boundary[]-1}
  s = Abs(boundary[i]);
  bb[] = BoundingBox Surface{s};
  extent = Max(Max(Abs(bb[1]), Abs(bb[4])), Max(Abs(bb[2]), Abs(bb[5])));
  If (bb[3] < tol)
    ignition[] += s;
  ElseIf (bb[0] > tube_length - tol)
    far[] += s;
  ElseIf (has_notch && bb[0] > x_a - tol && bb[3] < x_b + tol && bb[2] > -half_w - tol && bb[5] < half_w + tol && bb[1] > Sqrt((ro - notch_depth)^2 - half_w^2) - tol)
    notch[] += s;
  ElseIf (extent < mean_radius)
    inner[] += s;
  Else
    outer[] += s;
  EndIf
EndFor
Physical Surface("inner_surface", 1) = {inner[]};
Physical Surface("outer_surface", 2) = {outer[]};
If (has_notch)
  Physical Surface("notch", 3) = {notch[]};
EndIf
Physical Surface("ignition_end", 4) = {ignition[]};
Physical Surface("far_end", 5) = {far[]};
Physical Volume("tube", 1) = {volumes[]};
