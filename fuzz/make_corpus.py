#!/usr/bin/env python3
"""Writes the seed corpora fuzz/corpus/{obj,gltf,rasterizer}/ (small hand-made inputs, valid
and invalid). Run once; the files are committed. python3 fuzz/make_corpus.py"""
import base64, json, os, struct, zlib

here = os.path.dirname(os.path.abspath(__file__))


def out(target, name, data):
    d = os.path.join(here, "corpus", target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


# ---- OBJ: the bytes after the first NUL are the MTL file m.mtl ----
cube = "".join(f"v {x} {y} {z}\n" for x in (-1, 1) for y in (-1, 1) for z in (-1, 1))
cube_faces = "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n"
mtl = "newmtl red\nKd 1 0 0\nKs 0.5 0.5 0.5\nNs 32\nmap_Kd red.png\nnewmtl blue\nKd 0 0 1\nnorm n.png\nbump -bm 2 h.png\n"
out("obj", "triangle.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
out("obj", "quad_crlf.obj", "# quad\r\nv 0 0 0\r\nv 1 0 0\r\nv 1 1 0\r\nv 0 1 0\r\nf 1 2 3 4\r\n")
out("obj", "cube.obj", cube + cube_faces)
out("obj", "cube_uv_normals.obj",
    cube + "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\nvn 0 0 -1\nvn 1 0 0\n"
    "f 1/1/1 3/2/1 4/3/1 2/4/1\nf 5/1/2 6/2/2 8/3/2 7/4/2\nf 1//3 2//3 6//3 5//3\nf 3/1 7/2 8/3 4/4\n")
out("obj", "negative_indices.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 1 1 0\nf -3 -1 -2\n")
out("obj", "mtllib_two_materials.obj",
    "mtllib m.mtl\n" + cube + "usemtl red\nf 1 3 4 2\nf 5 6 8 7\nusemtl blue\nf 1 2 6 5\nf 3 7 8 4\n"
    "usemtl red\nf 1 5 7 3\nf 2 4 8 6\n\0" + mtl)
out("obj", "mtllib_missing.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n")
out("obj", "usemtl_undefined.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl green\nf 1 2 3\n\0" + mtl)
out("obj", "bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n")
out("obj", "index_zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n")
out("obj", "nan_position.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
out("obj", "zero_normal.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 0\nf 1//1 2//1 3//1\n")
out("obj", "tiny_normal.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 1e-30 0 1e-30\nf 1//1 2//1 3//1\n")
out("obj", "huge_coordinates.obj", "v 3e38 0 0\nv -3e38 3e38 0\nv 0 -3e38 3e38\nf 1 2 3\n")
out("obj", "degenerate.obj", "v 0 0 0\nv 0 0 0\nv 0 0 0\nv 1 1 1\nf 1 2 3\nf 1 2 4\n")
out("obj", "short_face.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n")
out("obj", "no_faces.obj", "v 0 0 0\nv 1 0 0\nl 1 2\np 1\n")
out("obj", "vertex_colors_w.obj", "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 1\nvt 0.5\nvt 1 1 0\nf 1/1 2/2 3/1\n")
out("obj", "groups_objects.obj", "o a\ng g1\nv 0 0 0\nv 1 0 0\nv 0 1 0\ns 1\nf 1 2 3\no b\ng g2\nv 1 1 0\ns off\nf 2 4 3\n")
out("obj", "bad_number.obj", "v 0 0 0\nv 1.x 0 0\nv 0 1 0\nf 1 2 3\n")
out("obj", "pentagon.obj", "v 0 0 0\nv 2 0 0\nv 3 1 0\nv 1 2 0\nv -1 1 0\nf 1 2 3 4 5\n")

# ---- glTF: one file, .glb when it starts with "glTF" ----


def png_1x1(rgba):
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    raw = b"\0" + bytes(rgba)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 1, 1, 8, 6, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def uri(b, mime="application/octet-stream"):
    return f"data:{mime};base64," + base64.b64encode(b).decode()


tri_pos = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
tri_nrm = struct.pack("<9f", 0, 0, 1, 0, 0, 1, 0, 0, 1)
tri_uv = struct.pack("<6f", 0, 0, 1, 0, 0, 1)
tri_tan = struct.pack("<12f", 1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, -1)
tri_idx = struct.pack("<3H", 0, 1, 2) + b"\0\0"


def gltf(buffers, views, accessors, prims, extra=None, nodes=None, scenes=True):
    g = {"asset": {"version": "2.0"},
         "buffers": [{"byteLength": len(b), "uri": uri(b)} for b in buffers],
         "bufferViews": views, "accessors": accessors,
         "meshes": [{"name": "m", "primitives": prims}]}
    g["nodes"] = nodes if nodes is not None else [{"mesh": 0}]
    if scenes:
        g["scenes"] = [{"nodes": [0]}]
        g["scene"] = 0
    g.update(extra or {})
    return json.dumps(g, separators=(",", ":"))


def acc(view, comp, count, typ, **kw):
    a = {"bufferView": view, "componentType": comp, "count": count, "type": typ}
    a.update(kw)
    return a


buf = tri_pos + tri_nrm + tri_uv + tri_tan + tri_idx
views = [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 36},
         {"buffer": 0, "byteOffset": 72, "byteLength": 24}, {"buffer": 0, "byteOffset": 96, "byteLength": 48},
         {"buffer": 0, "byteOffset": 144, "byteLength": 6}]
accs = [acc(0, 5126, 3, "VEC3", min=[0, 0, 0], max=[1, 1, 0]), acc(1, 5126, 3, "VEC3"), acc(2, 5126, 3, "VEC2"),
        acc(3, 5126, 3, "VEC4"), acc(4, 5123, 3, "SCALAR")]
full = {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2, "TANGENT": 3}
out("gltf", "triangle_positions_only.gltf", gltf([tri_pos], views[:1], accs[:1], [{"attributes": {"POSITION": 0}}]))
out("gltf", "triangle_full_indexed.gltf", gltf([buf], views, accs, [{"attributes": full, "indices": 4}]))
out("gltf", "strip_and_fan.gltf", gltf([buf], views, accs, [{"attributes": {"POSITION": 0, "NORMAL": 1}, "mode": 5},
                                                           {"attributes": {"POSITION": 0}, "mode": 6, "indices": 4}]))
png = png_1x1([200, 100, 50, 255])
out("gltf", "normal_mapped_material.gltf",
    gltf([buf], views, accs, [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2}, "material": 0}],
         {"materials": [{"name": "mat", "pbrMetallicRoughness": {"baseColorFactor": [1, 0.5, 0.25, 1],
                                                                  "baseColorTexture": {"index": 0}},
                         "normalTexture": {"index": 1, "scale": 0.5}}],
          "textures": [{"source": 0}, {"source": 1}],
          "images": [{"uri": uri(png, "image/png")}, {"uri": uri(png_1x1([128, 128, 255, 255]), "image/png")}]}))
out("gltf", "pbr_material_every_texture.gltf",
    gltf([buf], views, accs, [{"attributes": full, "indices": 4, "material": 0},
                              {"attributes": {"POSITION": 0, "NORMAL": 1}, "material": 1}],
         {"materials": [{"name": "every", "pbrMetallicRoughness": {"baseColorFactor": [1, 0.5, 0.25, 0.75],
                                                                    "baseColorTexture": {"index": 0, "extensions": {"KHR_texture_transform": {
                                                                        "offset": [0.5, 0], "rotation": 0.3, "scale": [2, 1]}}},
                                                                    "metallicFactor": 0.5, "roughnessFactor": 0.25,
                                                                    "metallicRoughnessTexture": {"index": 2}},
                         "normalTexture": {"index": 1, "scale": 2}, "occlusionTexture": {"index": 2, "strength": 0.5},
                         "emissiveFactor": [0.5, 0.25, 0], "emissiveTexture": {"index": 3},
                         "alphaMode": "MASK", "alphaCutoff": 0.6, "doubleSided": True},
                        {"name": "glass", "alphaMode": "BLEND"}],
          "samplers": [{"magFilter": 9728, "minFilter": 9986, "wrapS": 33071, "wrapT": 33648}, {}],
          "textures": [{"source": 0, "sampler": 0}, {"source": 1}, {"source": 1, "sampler": 1}, {"source": 0}],
          "images": [{"uri": uri(png, "image/png")}, {"uri": uri(png_1x1([128, 128, 255, 255]), "image/png")}]}))
out("gltf", "node_hierarchy_trs_mirror.gltf",
    gltf([buf], views, accs, [{"attributes": full, "indices": 4}],
         nodes=[{"children": [1, 2], "translation": [1, 2, 3], "rotation": [0, 0.7071068, 0, 0.7071068]},
                {"mesh": 0, "scale": [-1, 1, 1]},
                {"mesh": 0, "matrix": [2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1]}]))
out("gltf", "no_scenes_zero_scale.gltf",
    gltf([buf], views, accs, [{"attributes": full}], nodes=[{"mesh": 0, "scale": [0, 1, 1]}, {"mesh": 0}],
         scenes=False))
out("gltf", "quantized_u8_u16.gltf",
    gltf([struct.pack("<9H", 0, 0, 0, 65535, 0, 0, 0, 65535, 0) + b"\0\0" + struct.pack("<6B", 0, 0, 255, 0, 0, 255)
          + b"\0\0" + bytes([0, 1, 2])],
         [{"buffer": 0, "byteOffset": 0, "byteLength": 18}, {"buffer": 0, "byteOffset": 20, "byteLength": 6},
          {"buffer": 0, "byteOffset": 28, "byteLength": 3}],
         [acc(0, 5123, 3, "VEC3", normalized=True), acc(1, 5121, 3, "VEC2", normalized=True),
          acc(2, 5121, 3, "SCALAR")],
         [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2}],
         {"extensionsRequired": ["KHR_mesh_quantization"], "extensionsUsed": ["KHR_mesh_quantization"]}))
out("gltf", "accessor_out_of_bounds.gltf",
    gltf([tri_pos], [{"buffer": 0, "byteOffset": 12, "byteLength": 36}], [acc(0, 5126, 3, "VEC3")],
         [{"attributes": {"POSITION": 0}}]))
out("gltf", "index_out_of_range.gltf",
    gltf([tri_pos + struct.pack("<3H", 0, 1, 7)], [views[0], {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
         [accs[0], acc(1, 5123, 3, "SCALAR")], [{"attributes": {"POSITION": 0}, "indices": 1}]))
out("gltf", "node_cycle.gltf", gltf([tri_pos], views[:1], accs[:1], [{"attributes": {"POSITION": 0}}],
                                    nodes=[{"mesh": 0, "children": [1]}, {"children": [0]}]))
out("gltf", "draco_required.gltf",
    gltf([tri_pos], views[:1], accs[:1], [{"attributes": {"POSITION": 0}}],
         {"extensionsRequired": ["KHR_draco_mesh_compression"], "extensionsUsed": ["KHR_draco_mesh_compression"]}))
out("gltf", "sparse_accessor.gltf",
    gltf([tri_pos + struct.pack("<H", 1) + b"\0\0" + struct.pack("<3f", 5, 5, 5)],
         [views[0], {"buffer": 0, "byteOffset": 36, "byteLength": 2}, {"buffer": 0, "byteOffset": 40, "byteLength": 12}],
         [dict(acc(0, 5126, 3, "VEC3"), sparse={"count": 1, "indices": {"bufferView": 1, "componentType": 5123},
                                                "values": {"bufferView": 2}})],
         [{"attributes": {"POSITION": 0}}]))
out("gltf", "points_only.gltf", gltf([tri_pos], views[:1], accs[:1], [{"attributes": {"POSITION": 0}, "mode": 0}]))
out("gltf", "no_buffer_view.gltf", gltf([tri_pos], views[:1], [{"componentType": 5126, "count": 3, "type": "VEC3"}],
                                        [{"attributes": {"POSITION": 0}}]))
# COLOR_0 (float VEC4 and normalised u8 VEC4), KHR_materials_unlit, KHR_materials_emissive_strength,
# a textureInfo's texCoord 1, and the cameras: one of each kind, placed by nodes.
col_f = struct.pack("<12f", 1, 0, 0, 1, 0, 1, 0, 0.5, 0, 0, 1, 0.25)
col_u8 = bytes([255, 0, 0, 255, 0, 255, 0, 128, 0, 0, 255, 64])
out("gltf", "color0_unlit_emissive_strength.gltf",
    gltf([buf + col_f + col_u8], views + [{"buffer": 0, "byteOffset": 152, "byteLength": 48},
                                          {"buffer": 0, "byteOffset": 200, "byteLength": 12}],
         accs + [acc(5, 5126, 3, "VEC4"), acc(6, 5121, 3, "VEC4", normalized=True)],
         [{"attributes": dict(full, COLOR_0=5), "indices": 4, "material": 0},
          {"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2, "COLOR_0": 6}, "material": 1}],
         {"materials": [{"name": "flat", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0, "texCoord": 1}},
                         "alphaMode": "MASK", "extensions": {"KHR_materials_unlit": {}}},
                        {"name": "lamp", "emissiveFactor": [1, 0.5, 0.25],
                         "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 5}}}],
          "textures": [{"source": 0}], "images": [{"uri": uri(png, "image/png")}],
          "extensionsUsed": ["KHR_materials_unlit", "KHR_materials_emissive_strength"],
          "extensionsRequired": ["KHR_materials_unlit"]}))
out("gltf", "cameras.gltf",
    gltf([tri_pos], views[:1], accs[:1], [{"attributes": {"POSITION": 0}}],
         {"cameras": [{"name": "persp", "type": "perspective",
                       "perspective": {"yfov": 0.8, "znear": 0.1, "zfar": 100, "aspectRatio": 1.5}},
                      {"name": "ortho", "type": "orthographic",
                       "orthographic": {"xmag": 2, "ymag": 1, "znear": 0, "zfar": 10}},
                      {"type": "perspective", "perspective": {"yfov": 1.2, "znear": 0.01}}],
          "scenes": [{"nodes": [0, 1]}]},
         nodes=[{"mesh": 0}, {"camera": 0, "translation": [0, 0, 3], "children": [2, 3]},
                {"camera": 1, "rotation": [0, 0.7071068, 0, 0.7071068]}, {"camera": 2, "scale": [2, 2, 2]}]))
out("gltf", "camera_bad_yfov.gltf",
    gltf([tri_pos], views[:1], accs[:1], [{"attributes": {"POSITION": 0}}],
         {"cameras": [{"type": "perspective", "perspective": {"yfov": -1, "znear": 0.1}}], "scenes": [{"nodes": [0, 1]}]},
         nodes=[{"mesh": 0}, {"camera": 0}]))
out("gltf", "not_json.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [")


def glb(json_text, binary):
    j = json_text.encode()
    j += b" " * (-len(j) % 4)
    binary += b"\0" * (-len(binary) % 4)
    body = struct.pack("<II", len(j), 0x4E4F534A) + j + struct.pack("<II", len(binary), 0x004E4942) + binary
    return b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body


g = json.loads(gltf([buf], views, accs, [{"attributes": full, "indices": 4}]))
g["buffers"] = [{"byteLength": len(buf)}]
out("gltf", "triangle.glb", glb(json.dumps(g, separators=(",", ":")), buf))
out("gltf", "truncated.glb", glb(json.dumps(g, separators=(",", ":")), buf)[:40])

# ---- rasterizer: see rasterizer_target.cpp for the layout ----


def vert(x, y, z, w, c=(1, 0, 0, 1), uv=(0, 0)):
    return struct.pack("<10f", x, y, z, w, *c, *uv)


def head(w, h, flags, more, threads=1, tile=4, mode=0):
    """Bytes 0-7: the target, the draw's flags, and the mode compared with the single-threaded one."""
    return bytes([w - 1, h - 1, flags, more, threads - 1]) + struct.pack("<H", tile - 4) + bytes([mode])


SCANLINE, SCALAR, WIDE = 1, 1 << 1, 2 << 1


def subpixel(bits):
    return (bits + 1) << 3


tri = vert(-0.5, -0.5, 0.5, 1, (1, 0, 0, 1), (0, 0)) + vert(0.5, -0.5, 0.5, 1, (0, 1, 0, 1), (1, 0)) + \
    vert(0, 0.5, 0.5, 1, (0, 0, 1, 1), (0, 1))
depth = 1 | 2 | 4
out("rasterizer", "one_triangle.bin", head(16, 16, depth, 1) + tri)
out("rasterizer", "no_depth_buffer.bin", head(8, 5, 0, 0) + tri)
out("rasterizer", "cull_back.bin", head(16, 16, depth | (1 << 3), 1) + tri)
out("rasterizer", "cull_front_flat.bin", head(16, 16, depth | (2 << 3) | (2 << 5), 1) + tri)
out("rasterizer", "noperspective_discard.bin", head(16, 16, depth | (1 << 5), 1 | (1 << 3)) +
    vert(-1, -1, 0, 1, uv=(-1, 0)) + vert(1, -1, 0, 1, uv=(1, 0)) + vert(0, 1, 0, 1, uv=(1, 1)))
out("rasterizer", "near_plane_cut.bin", head(32, 32, depth, 1 | (2 << 3)) +
    vert(-1, -1, -1, 0.5) + vert(1, -1, 0.5, 1) + vert(0, 1, 2, 4))
out("rasterizer", "behind_the_eye.bin", head(32, 32, depth, 1 | (3 << 3)) +
    vert(-1, -1, 0.5, -1) + vert(1, -1, 0.5, 1) + vert(0, 1, 0.5, 1e-30))
out("rasterizer", "guard_band_huge.bin", head(64, 64, depth, 1) +
    vert(-1e30, -1, 0.5, 1) + vert(1e30, -1, 0.5, 1) + vert(0, 1e30, 0.5, 1))
inf, nan = float("inf"), float("nan")
out("rasterizer", "nonfinite.bin", head(16, 16, depth, 1) +
    vert(nan, 0, 0.5, 1) + vert(1, 0, 0.5, 1) + vert(0, 1, 0.5, 1) +
    vert(inf, 0, 0.5, 1) + vert(1, 0, 0.5, 1) + vert(0, 1, 0.5, 1) + tri)
out("rasterizer", "denormals.bin", head(16, 16, depth, 1) +
    vert(1e-40, 1e-40, 1e-40, 1e-39) + vert(1, 0, 0.5, 1) + vert(0, 1, 0.5, 1e-38))
out("rasterizer", "viewport_scissor.bin", head(32, 24, depth, 1 | 32 | 64) + struct.pack("<4h", -8, 4, 40, 16) +
    struct.pack("<4b", 2, 3, 20, 18) + tri)
out("rasterizer", "viewport_out_of_range.bin", head(8, 8, depth, 32) + struct.pack("<4h", 0, 0, 30000, 8) + tri)
out("rasterizer", "indexed_quad.bin", head(16, 16, depth | 128, 2) + bytes([1]) +
    vert(-1, -1, 0.2, 1) + vert(1, -1, 0.2, 1) + vert(1, 1, 0.2, 1) + vert(-1, 1, 0.2, 1) + bytes([0, 1, 2, 0, 2, 3]))
out("rasterizer", "sliver.bin", head(64, 64, depth, 3) +
    vert(-1, -1, 0.5, 1) + vert(1, 1, 0.5, 1) + vert(-0.999, -0.99899, 0.5, 1))
out("rasterizer", "depth_equal_cleared_half.bin", head(16, 16, depth, 4 | 128) + tri + tri)
out("rasterizer", "tiles_16_threads_scanline.bin", head(64, 64, depth, 1, threads=16, tile=8, mode=SCANLINE) +
    tri + vert(-1, -1, 0.2, 1) + vert(1, -1, 0.4, 1) + vert(1, 1, 0.6, 1))
out("rasterizer", "one_big_tile_wide.bin", head(64, 48, depth | (1 << 3), 2, threads=3, tile=4096, mode=WIDE) + tri)
out("rasterizer", "subpixel_bits_2_scalar.bin", head(32, 32, depth, 3, threads=2, tile=5, mode=SCALAR | subpixel(2)) +
    vert(-0.9, -0.7, 0.3, 1) + vert(0.8, -0.75, 0.6, 1.5) + vert(0.1, 0.9, 0.2, 0.7))
out("rasterizer", "wide_w_range.bin", head(64, 64, depth | (1 << 5), 2 << 3) +
    vert(-1e-19, -1e-19, 0, 1e-19) + vert(3e38, -3e38, 3e38, 3e38) + vert(0, 1, 0.5, 1))
