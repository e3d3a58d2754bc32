# Builds Quartet's Blender test scenes, exports each with Blender's own glTF exporter and renders
# its Cycles reference. Blender is needed only to regenerate them; the .glb files and
# references in assets/blender/ are committed and the tests read those.
#
#   blender -b --factory-startup --python tools/blender/make_scenes.py -- assets/blender [SCENE...] [SAMPLES]
#
# (Debian's blender 3.4.1; at 4096 samples on two cores about 2 minutes for the first three
# scenes, 2 more for blender-environment, 1 for blender-materials.) Scene names after the
# directory rebuild only those scenes and update only their entries in scenes.json, so the
# others' committed files are not churned, e.g.
#
#   blender -b --factory-startup --python tools/blender/make_scenes.py -- assets/blender blender-environment
#
# Where Cycles and Quartet agree, and how the script makes them agree:
# - Surfaces are built with the Principled BSDF, which is what the exporter understands. For the
#   Cycles render each Principled node is then replaced by the closure the glTF material means:
#   a Diffuse BSDF for specular-0 dielectrics (Principled's diffuse is Burley's, not Lambert's),
#   a Glass BSDF for transmission 1, roughness 0. Emission (colour × strength) is kept as is.
# - Emitting meshes are closed boxes with a black base colour: a Blender emitter emits from both
#   faces, glTF's from the front only; the inner faces then light only the box's own black
#   inside.
# - Point and spot lights have radius 0 and the sun angle 0 (delta lights, as in glTF); the
#   world is black; the light-path clamps are off, the bounce limits 64, the pixel filter a box.
# - Absorption: glTF's KHR_materials_volume attenuates by exp(−ln(1/C)·d/D) (C the attenuation
#   colour, D its distance), Cycles' Volume Absorption by exp(−density·(1 − C)·d); the exporter
#   writes C and D = 1/density unchanged, so for the render C becomes 1 + ln C (C > 1/e), which
#   makes the two coefficients equal.
# - Alpha mask (blender-materials): the exporter writes blend mode Clip as alphaMode MASK with
#   the alpha threshold as alphaCutoff; for the render a Principled node whose Alpha is linked
#   becomes Mix(alpha; Transparent BSDF, the Diffuse BSDF), which with a binary alpha and Closest
#   interpolation is the clip. A material marked "keep_principled" (the metallic-roughness
#   textured sphere) keeps its Principled BSDF: the models differ there, the test checks less.
# - Light reaching the camera only through glass from a delta light (a caustic of a point light)
#   cannot be found by a path tracer, Cycles included: the glass scene is lit by an emitter.
# - The environment scene's world is an equirectangular EXR the script writes itself (linear
#   float RGB; Image.save() would write a generated float image sRGB-encoded, save_render does
#   not). Cycles' Environment Texture, measured with a map whose texels hold their own column and
#   row: a direction d = (x, y, z) in Blender axes is looked up at u = 0.5 − atan2(y, x)/2π (the
#   column fraction, 0 = left edge) and t = acos(z)/π (the row fraction, 0 = the file's top row),
#   i.e. in glTF axes u = 0.5 + atan2(Z, X)/2π, t = acos(Y)/π. A Mapping node (Point, rotation
#   φ about Z) between Texture Coordinate "Generated" and the texture looks up Rz(φ)·d, which is
#   Ry(φ)·d in glTF axes, the same sign.
import json
import math
import os
import sys

import bpy
from mathutils import Euler, Vector

argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
OUT = os.path.abspath(argv[0] if argv else "assets/blender")
SAMPLES = next((int(a) for a in argv[1:] if a.isdigit()), 4096)
ONLY = [a for a in argv[1:] if not a.isdigit()]  # scene names; none = all of them
WIDTH, HEIGHT = 160, 90  # a non-square camera (16:9)


def reset():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    world = bpy.data.worlds.new("black")
    world.color = (0.0, 0.0, 0.0)
    world.use_nodes = True
    world.node_tree.nodes["Background"].inputs["Strength"].default_value = 0.0
    scene.world = world
    return scene


def principled(name, base=(0.8, 0.8, 0.8), emission=None, strength=1.0, transmission=0.0,
               ior=1.5, roughness=0.5, metallic=0.0, texture=None):
    m = bpy.data.materials.new(name)
    m.use_nodes = True
    p = m.node_tree.nodes["Principled BSDF"]
    p.inputs["Base Color"].default_value = (*base, 1.0)
    p.inputs["Specular"].default_value = 0.0
    p.inputs["Roughness"].default_value = roughness
    p.inputs["Metallic"].default_value = metallic
    p.inputs["Transmission"].default_value = transmission
    p.inputs["IOR"].default_value = ior
    if emission is not None:
        p.inputs["Emission"].default_value = (*emission, 1.0)
        p.inputs["Emission Strength"].default_value = strength
    if texture is not None:
        t = m.node_tree.nodes.new("ShaderNodeTexImage")
        t.image = texture
        t.interpolation = "Closest"
        m.node_tree.links.new(t.outputs["Color"], p.inputs["Base Color"])
    return m


def add_volume(material, color, density, thickness=1.0):
    """Absorption inside a transmissive material as Blender's exporter reads it into
    KHR_materials_volume: a Volume Absorption node (colour → attenuationColor, 1/density →
    attenuationDistance) and the thickness socket of a "glTF Material Output" node group."""
    nodes, links = material.node_tree.nodes, material.node_tree.links
    absorb = nodes.new("ShaderNodeVolumeAbsorption")
    absorb.inputs["Color"].default_value = (*color, 1.0)
    absorb.inputs["Density"].default_value = density
    links.new(absorb.outputs["Volume"], nodes["Material Output"].inputs["Volume"])
    group = bpy.data.node_groups.get("glTF Material Output")
    if group is None:
        group = bpy.data.node_groups.new("glTF Material Output", "ShaderNodeTree")
        group.inputs.new("NodeSocketFloat", "Thickness")
    settings = nodes.new("ShaderNodeGroup")
    settings.node_tree = group
    settings.inputs["Thickness"].default_value = thickness


def bump_image(name, size=64, periods=4, amplitude=0.6):
    """A tangent-space normal map of bumps varying along u and v (Non-Color data)."""
    img = bpy.data.images.new(name, size, size, alpha=False)
    img.colorspace_settings.name = "Non-Color"
    px = []
    k = 2.0 * math.pi * periods
    for y in range(size):  # Blender's rows run bottom-up: y grows with v_Blender, "up"
        for x in range(size):
            u, v = (x + 0.5) / size, (y + 0.5) / size
            n = Vector((-amplitude * math.cos(k * u), -0.5 * amplitude * math.cos(k * v), 1.0))
            n.normalize()
            px += [0.5 * (n.x + 1.0), 0.5 * (n.y + 1.0), 0.5 * (n.z + 1.0), 1.0]
    img.pixels = px
    img.file_format = "PNG"
    img.pack()
    return img


def checker_image(name, n=8, size=64, a=(0.9, 0.9, 0.9), b=(0.1, 0.1, 0.1)):
    img = bpy.data.images.new(name, size, size, alpha=False)
    px = []
    cell = size // n
    for y in range(size):
        for x in range(size):
            c = a if ((x // cell) + (y // cell)) % 2 == 0 else b
            px += [*c, 1.0]
    img.pixels = px
    img.file_format = "PNG"
    img.pack()
    return img


def holes_image(name, size=64, n=4, radius=5.5, a=(0.85, 0.25, 0.15), b=(0.15, 0.55, 0.75)):
    """An RGBA base-colour texture: n × n cells of two colours, each with a circular hole of the
    given radius in texels at its centre. The alpha is strictly binary: 0 in the holes, 1
    elsewhere (hole texels keep their cell's colour, so no lookup mixes in a stray colour)."""
    img = bpy.data.images.new(name, size, size, alpha=True)
    img.alpha_mode = "STRAIGHT"
    px = []
    cell = size // n
    for y in range(size):
        for x in range(size):
            c = a if ((x // cell) + (y // cell)) % 2 == 0 else b
            dx, dy = x % cell + 0.5 - 0.5 * cell, y % cell + 0.5 - 0.5 * cell
            px += [*c, 0.0 if dx * dx + dy * dy < radius * radius else 1.0]
    img.pixels = px
    img.file_format = "PNG"
    img.pack()
    return img


def metallic_roughness_image(name, size=64, n=8):
    """A glTF metallic-roughness texture (Non-Color): metallic (B) a checker of n × n cells of 0
    and 1, roughness (G) 0.3 in the left half and 0.7 in the right, R (occlusion) 1."""
    img = bpy.data.images.new(name, size, size, alpha=False)
    img.colorspace_settings.name = "Non-Color"
    px = []
    cell = size // n
    for y in range(size):
        for x in range(size):
            metallic = 1.0 if ((x // cell) + (y // cell)) % 2 == 0 else 0.0
            roughness = 0.3 if x < size // 2 else 0.7
            px += [1.0, roughness, metallic, 1.0]
    img.pixels = px
    img.file_format = "PNG"
    img.pack()
    return img


def mesh_object(name, material, maker, location=(0, 0, 0), rotation=(0, 0, 0), scale=(1, 1, 1),
                smooth=False):
    maker()
    obj = bpy.context.active_object
    obj.name = name
    obj.location = location
    obj.rotation_euler = Euler(rotation)
    obj.scale = scale
    obj.data.materials.append(material)
    if smooth:
        bpy.ops.object.shade_smooth()
    return obj


def emitter_box(name, location, size, strength, color=(1.0, 0.95, 0.85)):
    m = principled(name, base=(0.0, 0.0, 0.0), emission=color, strength=strength, roughness=1.0)
    return mesh_object(name, m, lambda: bpy.ops.mesh.primitive_cube_add(size=1.0),
                       location=location, scale=size)


def camera(location, target, lens=28.0):
    bpy.ops.object.camera_add(location=location)
    cam = bpy.context.active_object
    direction = Vector(target) - Vector(location)
    cam.rotation_euler = direction.to_track_quat("-Z", "Y").to_euler()
    cam.data.lens = lens
    cam.data.sensor_fit = "AUTO"
    bpy.context.scene.camera = cam
    return cam


def point_light(name, location, watts, color=(1.0, 1.0, 1.0)):
    data = bpy.data.lights.new(name, "POINT")
    data.energy = watts
    data.color = color
    data.shadow_soft_size = 0.0
    obj = bpy.data.objects.new(name, data)
    obj.location = location
    bpy.context.collection.objects.link(obj)
    return obj


def spot_light(name, location, target, watts, cone_degrees):
    data = bpy.data.lights.new(name, "SPOT")
    data.energy = watts
    data.shadow_soft_size = 0.0
    data.spot_size = math.radians(cone_degrees)
    data.spot_blend = 0.0
    obj = bpy.data.objects.new(name, data)
    obj.location = location
    obj.rotation_euler = (Vector(target) - Vector(location)).to_track_quat("-Z", "Y").to_euler()
    bpy.context.collection.objects.link(obj)
    return obj


def sun_light(name, direction_euler, strength):
    data = bpy.data.lights.new(name, "SUN")
    data.energy = strength
    data.angle = 0.0
    obj = bpy.data.objects.new(name, data)
    obj.rotation_euler = Euler(direction_euler)
    bpy.context.collection.objects.link(obj)
    return obj


def export(name):
    path = os.path.join(OUT, name + ".glb")
    bpy.ops.export_scene.gltf(filepath=path, export_format="GLB", export_lights=True,
                              export_cameras=True, export_apply=True, export_yup=True)
    return path


def cycles_closures_for_render():
    """Replaces each Principled BSDF by the closure its glTF material means (see the top)."""
    for m in bpy.data.materials:
        if not m.use_nodes:
            continue
        nodes, links = m.node_tree.nodes, m.node_tree.links
        p = nodes.get("Principled BSDF")
        if p is None or m.get("keep_principled"):
            continue
        out = nodes["Material Output"]
        base_link = p.inputs["Base Color"].links[0].from_socket if p.inputs["Base Color"].links else None
        base = tuple(p.inputs["Base Color"].default_value)
        if p.inputs["Transmission"].default_value >= 1.0:
            bsdf = nodes.new("ShaderNodeBsdfGlass")
            bsdf.distribution = "SHARP"
            bsdf.inputs["IOR"].default_value = p.inputs["IOR"].default_value
        else:
            bsdf = nodes.new("ShaderNodeBsdfDiffuse")
            bsdf.inputs["Roughness"].default_value = 0.0
        bsdf.inputs["Color"].default_value = base
        if base_link is not None:
            links.new(base_link, bsdf.inputs["Color"])
        if p.inputs["Normal"].links:  # a Normal Map node: the same tangent-space normal
            links.new(p.inputs["Normal"].links[0].from_socket, bsdf.inputs["Normal"])
        strength = p.inputs["Emission Strength"].default_value
        emission = tuple(p.inputs["Emission"].default_value)
        shader = bsdf.outputs["BSDF"]
        if strength > 0.0 and max(emission[:3]) > 0.0:
            e = nodes.new("ShaderNodeEmission")
            e.inputs["Color"].default_value = emission
            e.inputs["Strength"].default_value = strength
            add = nodes.new("ShaderNodeAddShader")
            links.new(bsdf.outputs["BSDF"], add.inputs[0])
            links.new(e.outputs["Emission"], add.inputs[1])
            shader = add.outputs["Shader"]
        if p.inputs["Alpha"].links:  # alpha mask (binary alpha): transparent where alpha is 0
            transparent = nodes.new("ShaderNodeBsdfTransparent")
            transparent.inputs["Color"].default_value = (1.0, 1.0, 1.0, 1.0)
            mix = nodes.new("ShaderNodeMixShader")
            links.new(p.inputs["Alpha"].links[0].from_socket, mix.inputs["Fac"])
            links.new(transparent.outputs["BSDF"], mix.inputs[1])
            links.new(shader, mix.inputs[2])
            shader = mix.outputs["Shader"]
        links.new(shader, out.inputs["Surface"])
        nodes.remove(p)
        for absorb in [n for n in nodes if n.bl_idname == "ShaderNodeVolumeAbsorption"]:
            c = absorb.inputs["Color"].default_value
            absorb.inputs["Color"].default_value = (*[1.0 + math.log(v) for v in c[:3]], 1.0)


def render(name):
    scene = bpy.context.scene
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = SAMPLES
    scene.cycles.use_adaptive_sampling = False
    scene.cycles.use_denoising = False
    scene.cycles.seed = 7
    scene.cycles.max_bounces = 64
    scene.cycles.diffuse_bounces = 64
    scene.cycles.glossy_bounces = 64
    scene.cycles.transmission_bounces = 64
    scene.cycles.transparent_max_bounces = 64
    scene.cycles.sample_clamp_direct = 0.0
    scene.cycles.sample_clamp_indirect = 0.0
    scene.cycles.caustics_reflective = True
    scene.cycles.caustics_refractive = True
    scene.cycles.blur_glossy = 0.0
    scene.cycles.filter_type = "BOX"
    scene.cycles.filter_width = 1.0
    scene.render.resolution_x = WIDTH
    scene.render.resolution_y = HEIGHT
    scene.render.resolution_percentage = 100
    scene.render.film_transparent = False
    scene.view_settings.view_transform = "Standard"
    scene.render.image_settings.file_format = "OPEN_EXR"
    scene.render.image_settings.color_depth = "32"
    scene.render.image_settings.exr_codec = "ZIP"
    scene.render.image_settings.color_mode = "RGB"
    scene.render.filepath = os.path.join(OUT, name + ".cycles.exr")
    bpy.ops.render.render(write_still=True)
    # A preview for people (sRGB, "Standard" view transform); the tests read the EXR.
    scene.render.image_settings.file_format = "PNG"
    scene.render.image_settings.color_depth = "8"
    bpy.data.images["Render Result"].save_render(filepath=os.path.join(OUT, name + ".cycles.png"))


def save_linear_exr(img, path):
    """Writes a float image as a linear 32-bit float RGB EXR (ZIP)."""
    settings = bpy.context.scene.render.image_settings
    settings.file_format = "OPEN_EXR"
    settings.color_depth = "32"
    settings.exr_codec = "ZIP"
    settings.color_mode = "RGB"
    img.save_render(filepath=path, scene=bpy.context.scene)


def direction_of_texel(col, row, width, height):
    """The Blender-axes direction Cycles' Environment Texture looks up at the centre of the texel
    (col, row), row 0 being the file's top row (the inverse of the mapping at the top)."""
    phi = math.pi * (1.0 - 2.0 * (col + 0.5) / width)  # atan2(y, x)
    theta = math.pi * (row + 0.5) / height             # acos(z)
    return Vector((math.sin(theta) * math.cos(phi), math.sin(theta) * math.sin(phi), math.cos(theta)))


def sky_image(name, path, width=256, height=128, sun_azimuth=60.0, sun_elevation=35.0,
              sun_sigma=2.0, sun_peak=200.0):
    """An equirectangular sky in the map's own frame (azimuth from +X towards +Y): blue above the
    horizon, brighter towards it, a dim warm ground below, a Gaussian sun (σ in degrees, peak
    radiance sun_peak) and a magenta band at azimuth 150°–200°, 0°–20° up, so that a mirrored
    or turned lookup is wrong. Written to path; returns the image loaded back from the file."""
    sa, se = math.radians(sun_azimuth), math.radians(sun_elevation)
    sun = Vector((math.cos(se) * math.cos(sa), math.cos(se) * math.sin(sa), math.sin(se)))
    zenith, horizon, ground = (0.08, 0.14, 0.32), (0.38, 0.42, 0.50), (0.12, 0.08, 0.05)
    band = (0.9, 0.15, 0.55)
    img = bpy.data.images.new(name + "-generated", width, height, alpha=False, float_buffer=True)
    px = [0.0] * (4 * width * height)
    for y in range(height):  # Blender's rows run bottom-up: buffer row y is the file's row h−1−y
        row = height - 1 - y
        for x in range(width):
            d = direction_of_texel(x, row, width, height)
            elevation = math.degrees(math.asin(max(-1.0, min(1.0, d.z))))
            azimuth = math.degrees(math.atan2(d.y, d.x)) % 360.0
            if d.z >= 0.0:
                w = d.z ** 0.5
                c = [h * (1.0 - w) + z * w for h, z in zip(horizon, zenith)]
                if 150.0 <= azimuth <= 200.0 and elevation <= 20.0:
                    c = list(band)
            else:
                c = list(ground)
            angle = math.degrees(d.angle(sun)) if d.length > 0 else 180.0
            g = sun_peak * math.exp(-0.5 * (angle / sun_sigma) ** 2)
            c = [v + g * k for v, k in zip(c, (1.0, 0.95, 0.85))]
            i = 4 * (y * width + x)
            px[i:i + 4] = [*c, 1.0]
    img.pixels = px
    save_linear_exr(img, path)
    bpy.data.images.remove(img)
    loaded = bpy.data.images.load(path)
    loaded.name = name
    loaded.colorspace_settings.name = "Linear"
    return loaded


def environment_world(image, strength, rotation_degrees):
    """World = Environment Texture (equirectangular, linear interpolation) × strength, the map
    turned by a Mapping node (Point, rotation about Z) fed by the view direction."""
    world = bpy.data.worlds.new("environment")
    world.use_nodes = True
    nodes, links = world.node_tree.nodes, world.node_tree.links
    background = nodes["Background"]
    background.inputs["Strength"].default_value = strength
    coords = nodes.new("ShaderNodeTexCoord")
    mapping = nodes.new("ShaderNodeMapping")
    mapping.vector_type = "POINT"
    mapping.inputs["Rotation"].default_value = (0.0, 0.0, math.radians(rotation_degrees))
    env = nodes.new("ShaderNodeTexEnvironment")
    env.image = image
    env.projection = "EQUIRECTANGULAR"
    env.interpolation = "Linear"
    links.new(coords.outputs["Generated"], mapping.inputs["Vector"])
    links.new(mapping.outputs["Vector"], env.inputs["Vector"])
    links.new(env.outputs["Color"], background.inputs["Color"])
    bpy.context.scene.world = world
    return world


# --- the scenes -------------------------------------------------------------------------------

def floor_and_wall(texture=None):
    floor = principled("floor", base=(0.8, 0.8, 0.8), roughness=1.0, texture=texture)
    mesh_object("floor", floor, lambda: bpy.ops.mesh.primitive_plane_add(size=8.0))
    wall = principled("wall", base=(0.6, 0.55, 0.5), roughness=1.0)
    mesh_object("wall", wall, lambda: bpy.ops.mesh.primitive_plane_add(size=8.0),
                location=(0, 3.0, 2.0), rotation=(math.radians(90), 0, 0))


def lights_scene():
    """Point, spot and sun lights, an emitting box, a textured floor, a smooth sphere and three
    instanced cubes under a rotated and scaled parent, seen by a 16:9 camera."""
    reset()
    floor_and_wall(texture=checker_image("checker"))
    sphere = principled("sphere", base=(0.2, 0.5, 0.8), roughness=1.0)
    mesh_object("sphere", sphere, lambda: bpy.ops.mesh.primitive_uv_sphere_add(
        radius=0.6, segments=48, ring_count=24), location=(-1.0, 0.5, 0.6), smooth=True)
    cube = principled("cube", base=(0.8, 0.3, 0.2), roughness=1.0)
    parent = bpy.data.objects.new("instances", None)
    bpy.context.collection.objects.link(parent)
    parent.location = (1.2, 0.2, 0.0)
    parent.rotation_euler = Euler((0.0, 0.0, math.radians(30)))
    parent.scale = (0.8, 0.8, 0.8)
    first = mesh_object("cube-0", cube, lambda: bpy.ops.mesh.primitive_cube_add(size=0.5),
                        location=(0.0, 0.0, 0.25))
    first.parent = parent
    for i, offset in enumerate([(0.8, 0.0, 0.25), (0.4, 0.7, 0.25)], start=1):
        inst = first.copy()  # linked duplicate: the same mesh data, one glTF mesh
        inst.name = "cube-%d" % i
        inst.location = offset
        inst.rotation_euler = Euler((0.0, 0.0, math.radians(15 * i)))
        bpy.context.collection.objects.link(inst)
        inst.parent = parent
    emitter_box("panel", location=(0.0, 1.5, 2.6), size=(0.8, 0.4, 0.05), strength=20.0)
    point_light("point", (1.5, -0.5, 2.0), 200.0)
    spot_light("spot", (-2.0, -1.0, 3.0), (-1.0, 0.5, 0.0), 300.0, 40.0)
    sun_light("sun", (math.radians(50), math.radians(10), math.radians(30)), 2.0)
    camera((0.0, -5.0, 2.2), (0.0, 0.5, 0.6))


def glass_scene():
    """A clear glass sphere (transmission 1, IOR 1.5, no volume), a tinted one that absorbs
    inside (KHR_materials_volume) and a diffuse one on a diffuse floor, lit by an emitting box."""
    reset()
    floor_and_wall()
    clear = principled("clear-glass", base=(1.0, 1.0, 1.0), transmission=1.0, roughness=0.0, ior=1.5)
    mesh_object("glass-sphere", clear, lambda: bpy.ops.mesh.primitive_uv_sphere_add(
        radius=0.45, segments=48, ring_count=24), location=(-1.0, 0.5, 0.45), smooth=True)
    tinted = principled("tinted-glass", base=(1.0, 1.0, 1.0), transmission=1.0, roughness=0.0, ior=1.5)
    add_volume(tinted, color=(0.9, 0.6, 0.45), density=1.5)
    mesh_object("tinted-sphere", tinted, lambda: bpy.ops.mesh.primitive_uv_sphere_add(
        radius=0.45, segments=48, ring_count=24), location=(0.0, 0.8, 0.45), smooth=True)
    diffuse = principled("diffuse-sphere", base=(0.7, 0.7, 0.2), roughness=1.0)
    mesh_object("diffuse-sphere", diffuse, lambda: bpy.ops.mesh.primitive_uv_sphere_add(
        radius=0.45, segments=48, ring_count=24), location=(1.0, 0.5, 0.45), smooth=True)
    emitter_box("panel", location=(0.0, 0.0, 3.0), size=(1.5, 1.5, 0.05), strength=8.0)
    camera((0.0, -4.0, 1.8), (0.0, 0.5, 0.5), lens=30.0)


def textures_scene():
    """A checker floor whose texture is scaled, turned and shifted by a Mapping node
    (KHR_texture_transform), a wall with a tangent-space normal map of bumps, and a smooth
    sphere coloured by its vertices (COLOR_0), under a point light and an emitting box."""
    reset()
    floor = principled("floor", base=(0.8, 0.8, 0.8), roughness=1.0, texture=checker_image("checker"))
    nodes, links = floor.node_tree.nodes, floor.node_tree.links
    uv = nodes.new("ShaderNodeTexCoord")
    mapping = nodes.new("ShaderNodeMapping")
    mapping.vector_type = "POINT"
    mapping.inputs["Location"].default_value = (0.3, 0.1, 0.0)
    mapping.inputs["Rotation"].default_value = (0.0, 0.0, math.radians(25))
    mapping.inputs["Scale"].default_value = (3.0, 2.0, 1.0)
    links.new(uv.outputs["UV"], mapping.inputs["Vector"])
    tex = [n for n in nodes if n.bl_idname == "ShaderNodeTexImage"][0]
    links.new(mapping.outputs["Vector"], tex.inputs["Vector"])
    mesh_object("floor", floor, lambda: bpy.ops.mesh.primitive_plane_add(size=8.0))
    wall = principled("bumpy-wall", base=(0.6, 0.55, 0.5), roughness=1.0)
    bump = wall.node_tree.nodes.new("ShaderNodeTexImage")
    bump.image = bump_image("bumps", periods=16)
    bump.interpolation = "Linear"
    normal_map = wall.node_tree.nodes.new("ShaderNodeNormalMap")
    normal_map.space = "TANGENT"
    wall.node_tree.links.new(bump.outputs["Color"], normal_map.inputs["Color"])
    wall.node_tree.links.new(normal_map.outputs["Normal"],
                             wall.node_tree.nodes["Principled BSDF"].inputs["Normal"])
    mesh_object("wall", wall, lambda: bpy.ops.mesh.primitive_plane_add(size=8.0),
                location=(0, 3.0, 2.0), rotation=(math.radians(90), 0, 0))

    painted = principled("painted", base=(1.0, 1.0, 1.0), roughness=1.0)
    sphere = mesh_object("painted-sphere", painted, lambda: bpy.ops.mesh.primitive_uv_sphere_add(
        radius=0.7, segments=48, ring_count=24), location=(0.0, 0.6, 0.7), smooth=True)
    colors = sphere.data.color_attributes.new("Col", "FLOAT_COLOR", "POINT")
    for i, v in enumerate(sphere.data.vertices):
        z = v.co.z / 0.7  # −1 … 1 from pole to pole: red below, blue above, green round the middle
        colors.data[i].color = (max(0.0, -z), 1.0 - abs(z), max(0.0, z), 1.0)
    attr = painted.node_tree.nodes.new("ShaderNodeVertexColor")
    attr.layer_name = "Col"
    painted.node_tree.links.new(attr.outputs["Color"],
                                painted.node_tree.nodes["Principled BSDF"].inputs["Base Color"])
    emitter_box("panel", location=(0.0, 1.0, 2.8), size=(1.0, 0.5, 0.05), strength=15.0)
    point_light("point", (-1.5, -0.5, 2.0), 150.0)
    camera((0.0, -4.5, 2.4), (0.0, 0.6, 0.4))


def environment_scene():
    """Lit only by the world: an equirectangular EXR sky (gradient, warm ground, a Gaussian sun of
    peak radiance 200, a magenta band on one side) at strength 1.5, turned 30 degrees about the up
    axis by a Mapping node; a grey floor, a smooth sphere and a box, all diffuse; no lamps and no
    emitters."""
    reset()
    name, strength, rotation = "blender-environment", 1.5, 30.0
    image = sky_image(name + ".world", os.path.join(OUT, name + ".world.exr"))
    environment_world(image, strength, rotation)
    floor = principled("floor", base=(0.6, 0.6, 0.6), roughness=1.0)
    mesh_object("floor", floor, lambda: bpy.ops.mesh.primitive_plane_add(size=20.0))
    sphere = principled("sphere", base=(0.25, 0.6, 0.3), roughness=1.0)
    mesh_object("sphere", sphere, lambda: bpy.ops.mesh.primitive_uv_sphere_add(
        radius=0.6, segments=48, ring_count=24), location=(-0.7, 0.6, 0.6), smooth=True)
    box = principled("box", base=(0.8, 0.55, 0.2), roughness=1.0)
    mesh_object("box", box, lambda: bpy.ops.mesh.primitive_cube_add(size=0.8),
                location=(0.8, -0.2, 0.4), rotation=(0.0, 0.0, math.radians(20)))
    camera((3.0, -5.2, 2.0), (0.0, 0.3, 0.5))
    # In glTF axes the Mapping node's Rz(+30°) is Ry(+30°): Quartet's --environment-rotation 30.
    return {"environment": {"file": name + ".world.exr", "strength": strength,
                            "rotationDegrees": rotation}}


def materials_scene():
    """An alpha-masked plane (alphaMode MASK, cutoff 0.5, double-sided) with a binary-alpha RGBA
    texture of circular holes, standing on a diffuse floor before a diffuse wall, its holes
    throwing a pattern of light into its shadow from a point light behind it; a small sphere
    whose metallic and roughness come from a metallic-roughness texture (kept as Cycles'
    Principled BSDF); an emitting box lights the front."""
    reset()
    floor_and_wall()
    # The alpha mask: Principled with the texture's colour and alpha, blend mode Clip at 0.5,
    # which the exporter writes as alphaMode MASK, alphaCutoff 0.5 and (backface culling off)
    # doubleSided. For Cycles the closure replacement makes it Mix(alpha; Transparent, Diffuse).
    cutout = principled("cutout", base=(1.0, 1.0, 1.0), roughness=1.0, texture=holes_image("holes"))
    cutout.blend_method = "CLIP"
    cutout.alpha_threshold = 0.5
    cutout.use_backface_culling = False
    cutout.shadow_method = "CLIP"
    nodes = cutout.node_tree.nodes
    tex = [n for n in nodes if n.bl_idname == "ShaderNodeTexImage"][0]  # Closest interpolation
    cutout.node_tree.links.new(tex.outputs["Alpha"], nodes["Principled BSDF"].inputs["Alpha"])
    mesh_object("cutout", cutout, lambda: bpy.ops.mesh.primitive_plane_add(size=1.5),
                location=(-0.3, 0.5, 0.75), rotation=(math.radians(90), 0, 0))
    # The metallic-roughness texture: Separate Color (RGB) of a Non-Color image, G → Roughness,
    # B → Metallic, which the exporter writes as metallicRoughnessTexture. Cycles renders the
    # Principled BSDF itself (multiscatter GGX, Burley diffuse): Quartet's model differs there.
    metal = principled("textured-metal", base=(0.9, 0.65, 0.3), roughness=1.0, metallic=1.0)
    metal["keep_principled"] = True
    nodes, links = metal.node_tree.nodes, metal.node_tree.links
    mr = nodes.new("ShaderNodeTexImage")
    mr.image = metallic_roughness_image("metallic-roughness")
    mr.interpolation = "Closest"
    separate = nodes.new("ShaderNodeSeparateColor")
    separate.mode = "RGB"
    links.new(mr.outputs["Color"], separate.inputs["Color"])
    links.new(separate.outputs["Green"], nodes["Principled BSDF"].inputs["Roughness"])
    links.new(separate.outputs["Blue"], nodes["Principled BSDF"].inputs["Metallic"])
    mesh_object("metal-sphere", metal, lambda: bpy.ops.mesh.primitive_uv_sphere_add(
        radius=0.35, segments=48, ring_count=24), location=(1.5, -0.3, 0.35), smooth=True)
    emitter_box("panel", location=(0.3, -1.2, 3.0), size=(1.0, 0.5, 0.05), strength=20.0)
    point_light("point", (-1.2, 1.6, 3.5), 300.0)
    camera((0.0, -5.0, 2.2), (0.0, 0.5, 0.6))


SCENES = {"blender-lights": lights_scene, "blender-glass": glass_scene,
          "blender-textures": textures_scene, "blender-environment": environment_scene,
          "blender-materials": materials_scene}
unknown = [n for n in ONLY if n not in SCENES]
if unknown:
    sys.exit("unknown scene(s) %s; the scenes are %s" % (", ".join(unknown), ", ".join(SCENES)))

os.makedirs(OUT, exist_ok=True)
manifest_path = os.path.join(OUT, "scenes.json")
manifest = {}
if ONLY and os.path.exists(manifest_path):  # keep the other scenes' entries as they are
    with open(manifest_path) as f:
        manifest = json.load(f)
for name, build in SCENES.items():
    if ONLY and name not in ONLY:
        continue
    extra = build() or {}
    export(name)
    cycles_closures_for_render()
    render(name)
    manifest[name] = {"cyclesSamples": SAMPLES, "width": WIDTH, "height": HEIGHT,
                      "blender": bpy.app.version_string, "what": " ".join(build.__doc__.split()),
                      **extra}
with open(manifest_path, "w") as f:
    json.dump(manifest, f, indent=2)
    f.write("\n")
