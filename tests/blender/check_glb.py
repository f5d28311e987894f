# Imports a mocapblend .glb into Blender and checks it against the CSV of the same solve (tests/blender).
#
#   blender -b --factory-startup --python-exit-code 1 --python check_glb.py -- TAKE.glb TAKE.csv TAKE.anim
#
# TAKE.csv is `mocapblend retarget ... --out TAKE.csv` (header `frame,time,<region>/<shape>,...`, every pair) and
# TAKE.anim the Maya curves of the same solve: one curve per exported pair (docs/EXPORT_FORMATS.md), which is the
# list of pairs the glTF must have as morph targets (docs/GLTF_EXPORT.md: pairs whose r_k * delta_i is zero
# everywhere are left out). Checks, on what Blender's own glTF importer made of the file:
#   - one mesh with shape keys; its keys are 'Basis' then exactly the exported pairs as '<shape>.<region>', in the
#     CSV's region-major order, and each moves some vertex;
#   - exactly one action drives those shape keys, with one LINEAR fcurve per key and one keyframe per CSV row;
#   - each fcurve, evaluated at frame = time * scene fps for every CSV row, equals the CSV weight, and halfway
#     between two rows it equals their mean (linear interpolation).
# Prints the counts and the largest difference. Exit 0 when everything holds, 1 with one line per problem
# otherwise, 77 when this Blender cannot run the check (no numpy for its glTF importer).
import re
import sys

# At a key the curve is the glTF's float32 weight: within half an ulp (3e-8 for a weight <= 1) of the CSV's double.
KEY_TOLERANCE = 1e-7
# Between keys Blender interpolates in float32 frames: the fraction of the way is off by up to about two ulps of the
# frame number over the key spacing (2 * 1.5e-5 / 0.4 at frame 240 of a 60 fps take in a 24 fps scene), times the
# change between the two keys.
BETWEEN_TOLERANCE_PER_CHANGE = 2e-4
MAX_PROBLEMS_SHOWN = 20


def fail(problems):
  for line in problems[:MAX_PROBLEMS_SHOWN]:
    print("check_glb: MISMATCH: " + line)
  if len(problems) > MAX_PROBLEMS_SHOWN:
    print("check_glb: ... and %d more problems" % (len(problems) - MAX_PROBLEMS_SHOWN))
  sys.exit(1)


def arguments():
  args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
  if len(args) != 3:
    print("usage: blender -b --python check_glb.py -- TAKE.glb TAKE.csv TAKE.anim")
    sys.exit(2)
  return args


def read_csv(path):
  """Header and rows (floats) of a mocapblend weight CSV; lines starting with '#' are comments."""
  with open(path, encoding="utf-8") as f:
    lines = [line.rstrip("\n") for line in f if line.strip() and not line.startswith("#")]
  header = lines[0].split(",")
  if header[:2] != ["frame", "time"]:
    fail(["%s: header starts %s, expected frame,time" % (path, header[:2])])
  rows = []
  for number, line in enumerate(lines[1:], start=2):
    fields = line.split(",")
    if len(fields) != len(header):
      fail(["%s: line %d has %d fields, the header %d" % (path, number, len(fields), len(header))])
    rows.append([float(x) for x in fields])
  return header, rows


def maya_name(shape, region):
  """The .anim curve name of a pair, as docs/EXPORT_FORMATS.md defines it (without the _2, _3 of collisions)."""
  name = re.sub(r"[^A-Za-z0-9_]", "_", shape + "_" + region)
  return "_" + name if name[0].isdigit() else name


def anim_curve_names(path):
  with open(path, encoding="utf-8") as f:
    return [line.split()[2] for line in f if line.startswith("anim weight.")]


def main():
  glb_path, csv_path, anim_path = arguments()

  # Debian's Blender 3.4 glTF importer uses numpy.bool, an alias numpy 1.24 removed.
  try:
    import numpy
  except ImportError:
    print("check_glb: SKIPPED: this Blender's Python has no numpy, which its glTF importer needs "
          "(Debian: apt-get install python3-numpy)")
    sys.exit(77)
  if "bool" not in vars(numpy):  # (hasattr would warn)
    numpy.bool = bool
  import bpy

  header, rows = read_csv(csv_path)
  pairs = [tuple(column.split("/", 1)) for column in header[2:]]  # (region, shape), region-major
  by_maya_name = {}
  for region, shape in pairs:
    by_maya_name.setdefault(maya_name(shape, region), []).append((region, shape))
  exported = set()
  problems = []
  for name in anim_curve_names(anim_path):
    match = by_maya_name.get(name, [])
    if len(match) != 1:
      problems.append("%s: curve %s names %d CSV pairs, expected 1" % (anim_path, name, len(match)))
    else:
      exported.add(match[0])
  if problems:
    fail(problems)
  expected_keys = ["%s.%s" % (shape, region) for region, shape in pairs if (region, shape) in exported]
  column_of = {"%s.%s" % (shape, region): 2 + c for c, (region, shape) in enumerate(pairs)}

  result = bpy.ops.import_scene.gltf(filepath=glb_path)
  if result != {"FINISHED"}:
    fail(["%s: the glTF importer returned %s" % (glb_path, result)])

  # the mesh: the one object whose data has shape keys (the factory scene's cube has none)
  meshes = [o for o in bpy.data.objects if o.type == "MESH" and o.data.shape_keys is not None]
  if len(meshes) != 1:
    fail(["%s: %d meshes with shape keys after import, expected 1" % (glb_path, len(meshes))])
  mesh = meshes[0]
  key = mesh.data.shape_keys
  names = [block.name for block in key.key_blocks]
  if names[:1] != ["Basis"]:
    problems.append("the first shape key is %s, expected Basis" % names[:1])
  if names[1:] != expected_keys:
    missing = [n for n in expected_keys if n not in names]
    extra = [n for n in names[1:] if n not in expected_keys]
    problems.append("shape keys are not the %d exported pairs in region-major order: missing %s, extra %s%s" %
                    (len(expected_keys), missing, extra, "" if missing or extra else ", order differs"))
    fail(problems)

  # each key moves some vertex (zero targets are not exported)
  basis = [v.co.copy() for v in key.key_blocks[0].data]
  for block in key.key_blocks[1:]:
    moved = max((p.co - b).length for p, b in zip(block.data, basis))
    if moved == 0.0:
      problems.append("shape key %s moves no vertex" % block.name)

  # the action(s) driving the shape keys
  pattern = re.compile(r'^key_blocks\["(.*)"\]\.value$')
  actions = [a for a in bpy.data.actions if any(pattern.match(c.data_path) for c in a.fcurves)]
  if len(actions) != 1:
    fail(problems + ["%d actions animate shape keys, expected 1: %s" % (len(actions), [a.name for a in actions])])
  action = actions[0]
  if key.animation_data is None or key.animation_data.action != action:
    problems.append("action %s is not the shape keys' active action" % action.name)
  curves = {}
  for curve in action.fcurves:
    match = pattern.match(curve.data_path)
    if match is None or match.group(1) not in column_of or match.group(1) in curves:
      problems.append("action %s: unexpected fcurve %s[%d]" % (action.name, curve.data_path, curve.array_index))
      continue
    curves[match.group(1)] = curve
  for name in expected_keys:
    if name not in curves:
      problems.append("action %s has no fcurve for shape key %s" % (action.name, name))
  if problems:
    fail(problems)

  # the curves against the CSV at frame = time * fps, at every row and halfway between rows
  scene = bpy.context.scene
  fps = scene.render.fps / scene.render.fps_base
  max_key_difference, worst_key, max_between_difference, worst_between = 0.0, "", 0.0, ""
  for name in expected_keys:
    curve, column = curves[name], column_of[name]
    if len(curve.keyframe_points) != len(rows):
      problems.append("fcurve %s has %d keyframes, the CSV %d rows" % (name, len(curve.keyframe_points), len(rows)))
    bad_interpolation = [k for k in curve.keyframe_points if k.interpolation != "LINEAR"]
    if bad_interpolation:
      problems.append("fcurve %s: %d keyframes are not LINEAR" % (name, len(bad_interpolation)))
    for row in rows:
      frame, expected = row[1] * fps, row[column]
      difference = abs(curve.evaluate(frame) - expected)
      if difference > max_key_difference:
        max_key_difference, worst_key = difference, "%s at frame %d" % (name, row[0])
      if difference > KEY_TOLERANCE * max(1.0, abs(expected)):
        problems.append("fcurve %s at frame %d (Blender frame %.4f): %.9g, the CSV %.9g (difference %.3g > %g)" %
                        (name, row[0], frame, curve.evaluate(frame), expected, difference, KEY_TOLERANCE))
    for a, b in zip(rows, rows[1:]):
      frame, expected = (a[1] + b[1]) / 2 * fps, (a[column] + b[column]) / 2
      difference = abs(curve.evaluate(frame) - expected)
      tolerance = KEY_TOLERANCE + BETWEEN_TOLERANCE_PER_CHANGE * abs(b[column] - a[column])
      if difference > max_between_difference:
        max_between_difference, worst_between = difference, "%s between frames %d and %d" % (name, a[0], b[0])
      if difference > tolerance:
        problems.append("fcurve %s between frames %d and %d (Blender frame %.4f): %.9g, the CSV's mean %.9g "
                        "(difference %.3g > %.3g)" % (name, a[0], b[0], frame, curve.evaluate(frame), expected,
                                                      difference, tolerance))

  print("check_glb: %d shape keys (<shape>.<region>, of %d CSV pairs), %d action (%s) with %d fcurves, "
        "%d keyframes each, scene fps %g" % (len(expected_keys), len(pairs), len(actions), action.name, len(curves),
                                             len(rows), fps))
  print("check_glb: largest curve difference from the CSV at the rows' times: %.3g (%s), tolerance %g" %
        (max_key_difference, worst_key, KEY_TOLERANCE))
  print("check_glb: largest difference halfway between rows from the rows' mean: %.3g (%s)" %
        (max_between_difference, worst_between))
  if problems:
    fail(problems)
  print("check_glb: OK")


main()
