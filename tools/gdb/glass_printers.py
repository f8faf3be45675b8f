# gdb pretty-printers for Glass: GLM vectors and matrices as GLSL writes them, and Glass's
# pipeline types (Fragment, Triangle, DrawStats, Rect) with what a student wants to see first.
#
#   (gdb) source tools/gdb/glass_printers.py
#   (gdb) print fragment.varyings
#   $1 = {texture_coord = vec2(0.40625, 0.71875)}
#   (gdb) glass-fragment    # select glass::process_fragment's frame (the shader's caller), print the fragment
#   (gdb) glass-shader      # run on into the shader's fragment() for this pixel: the shader's first line
#
# GLASS_BREAK_AT=X,Y makes Glass stop just before the fragment shader runs for pixel (X, Y)
# (rasterizer/pipeline/debug_break.hpp); docs/debugging.md, "Stepping through a pixel in gdb".
#
# Numbers are printed as gdb prints them (a float with up to 9 significant digits, which reads
# back to the same float), so what you see is exactly what the pipeline holds.
# std::optional<glm::vec4> (a shader's result) is printed by libstdc++'s own printers.

import re

import gdb
import gdb.printing

_PREFIX = {"float": "", "double": "d", "int": "i", "unsigned int": "u", "bool": "b"}
_COMPONENTS = ("x", "y", "z", "w")


def _deref(value):
    """The object a reference (a function's `const Triangle<N>& t`) refers to; the value otherwise."""
    if value.type.code in (gdb.TYPE_CODE_REF, getattr(gdb, "TYPE_CODE_RVALUE_REF", gdb.TYPE_CODE_REF)):
        return value.referenced_value()
    return value


def _number(value):
    """A scalar as gdb prints it: 0.5, 1, -3, true."""
    return value.format_string(raw=True, pretty_structs=False)


def _vec_components(value, length):
    # glm::vec's members are anonymous unions {x, r, s}, {y, g, t}, ...: gdb looks through them.
    return [_number(value[_COMPONENTS[i]]) for i in range(length)]


def _vec_name(length, scalar):
    return _PREFIX.get(scalar, scalar + " ") + "vec" + str(length)


def _vec_string(value):
    t = value.type.strip_typedefs()
    length = int(t.template_argument(0))
    scalar = str(t.template_argument(1).strip_typedefs())
    return "%s(%s)" % (_vec_name(length, scalar), ", ".join(_vec_components(value, length)))


class VecPrinter:
    """glm::vec<L, T, Q>: vec3(0.5, 0.25, 1), ivec2(160, 120)."""

    def __init__(self, value):
        self.value = _deref(value)

    def to_string(self):
        return _vec_string(self.value)


class MatPrinter:
    """glm::mat<C, R, T, Q> by columns, as GLSL's constructor takes them:
    mat3(vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 1))."""

    def __init__(self, value):
        self.value = _deref(value)

    def to_string(self):
        t = self.value.type.strip_typedefs()
        columns, rows = int(t.template_argument(0)), int(t.template_argument(1))
        scalar = str(t.template_argument(2).strip_typedefs())
        name = _PREFIX.get(scalar, scalar + " ") + "mat" + (str(columns) if columns == rows else "%dx%d" % (columns, rows))
        data = self.value["value"]
        return "%s(%s)" % (name, ", ".join(_vec_string(data[i]) for i in range(columns)))


class FragmentPrinter:
    """glass::Fragment<V>: the pixel, its depth and facing, and the varyings (the pipeline's
    internals, triangle_, lambda_, mu_, mode_, are left out; print fragment.lambda_ for them)."""

    def __init__(self, value):
        self.value = _deref(value)

    def to_string(self):
        pixel = self.value["pixel"]
        return "Fragment at pixel (%s, %s)" % (_number(pixel["x"]), _number(pixel["y"]))

    def children(self):
        names = [f.name for f in self.value.type.strip_typedefs().fields()]
        for name in ("pixel", "position", "depth", "front_facing", "primitive_id", "varyings"):
            if name in names:
                yield name, self.value[name]


class TrianglePrinter:
    """glass::Triangle<N> after setup: each vertex's window position in pixels (snapped to
    1/256), depth z/w and clip w, then the varyings, facing and bounds."""

    def __init__(self, value):
        self.value = _deref(value)

    def to_string(self):
        t = self.value.type.strip_typedefs()
        return "Triangle<%d> %s, area %g px" % (int(t.template_argument(0)),
                                                "front" if bool(self.value["front_facing"]) else "back",
                                                int(self.value["area2"]) / 2.0 / 65536.0)

    def children(self):
        n = int(self.value.type.strip_typedefs().template_argument(0))
        window, z, q = self.value["window"]["_M_elems"], self.value["z"]["_M_elems"], self.value["q"]["_M_elems"]
        varyings = self.value["varyings"]["_M_elems"]
        for i in range(3):
            x, y = int(window[i]["_M_elems"][0]), int(window[i]["_M_elems"][1])
            inv_w = float(q[i])
            w = "%g" % (1.0 / inv_w) if inv_w != 0 else "inf"
            floats = ", ".join(_number(varyings[i]["_M_elems"][j]) for j in range(n))
            yield "v%d" % i, "window (%g, %g), z %s, w %s, varyings {%s}" % (x / 256.0, y / 256.0, _number(z[i]), w,
                                                                         floats)
        yield "front_facing", self.value["front_facing"]
        yield "bounds", self.value["bounds"]


class RectPrinter:
    """glass::Rect, half-open: Rect [0, 640) x [0, 480)."""

    def __init__(self, value):
        self.value = _deref(value)

    def to_string(self):
        v = self.value
        return "Rect [%d, %d) x [%d, %d)" % (int(v["x0"]), int(v["x1"]), int(v["y0"]), int(v["y1"]))


class DrawStatsPrinter:
    """glass::DrawStats: a one-line summary, then every counter."""

    def __init__(self, value):
        self.value = _deref(value)

    def to_string(self):
        v = self.value
        return "DrawStats: %d triangles in, %d rasterized, %d fragments shaded" % (
            int(v["triangles_in"]), int(v["triangles_rasterized"]), int(v["fragments_shaded"]))

    def children(self):
        for field in self.value.type.strip_typedefs().fields():
            if not field.is_base_class and field.name and not getattr(field, "artificial", False):
                try:
                    yield field.name, self.value[field.name]
                except gdb.error:
                    pass


def build_pretty_printer():
    pp = gdb.printing.RegexpCollectionPrettyPrinter("glass")
    pp.add_printer("glm::vec", r"^glm::vec<", VecPrinter)
    pp.add_printer("glm::mat", r"^glm::mat<", MatPrinter)
    pp.add_printer("glass::Fragment", r"^glass::Fragment<", FragmentPrinter)
    pp.add_printer("glass::Triangle", r"^glass::Triangle<", TrianglePrinter)
    pp.add_printer("glass::Rect", r"^glass::Rect$", RectPrinter)
    pp.add_printer("glass::DrawStats", r"^glass::DrawStats$", DrawStatsPrinter)
    return pp


def _process_fragment_frame(command):
    """The innermost frame of glass::process_fragment (pipeline/fragment_stage.hpp) at or above the selected one."""
    frame = gdb.selected_frame()
    while frame is not None:
        if re.match(r"^(void )?glass::process_fragment<", frame.name() or ""):
            return frame
        frame = frame.older()
    raise gdb.GdbError("%s: no glass::process_fragment frame on the stack (did GLASS_BREAK_AT=X,Y stop the "
                       "program? was it compiled with -g?)" % command)


class GlassFragmentCommand(gdb.Command):
    """glass-fragment: select the frame of glass::process_fragment, where the fragment shader is
    called (its locals: `fragment`, `shader`, `t` the triangle, `target`, `stats`), and print the
    fragment. Use it once GLASS_BREAK_AT=X,Y has stopped the program."""

    def __init__(self):
        super().__init__("glass-fragment", gdb.COMMAND_STACK)

    def invoke(self, argument, from_tty):
        _process_fragment_frame("glass-fragment").select()
        gdb.execute("frame")
        gdb.execute("print fragment")


class GlassShaderCommand(gdb.Command):
    """glass-shader: run on into the shader's fragment() for the pixel GLASS_BREAK_AT stopped at (a
    temporary breakpoint on <Shader>::fragment, then continue): the first line of your shader,
    with its Fragment argument, for exactly that pixel. Then step with `next` and `step`."""

    def __init__(self):
        super().__init__("glass-shader", gdb.COMMAND_RUNNING)

    def invoke(self, argument, from_tty):
        shader_type = _process_fragment_frame("glass-shader").read_var("shader").type.strip_typedefs()
        if shader_type.code == gdb.TYPE_CODE_REF:
            shader_type = shader_type.target()
        name = shader_type.unqualified().strip_typedefs().name
        gdb.execute("tbreak %s::fragment" % name)
        gdb.execute("continue")


gdb.printing.register_pretty_printer(gdb.current_objfile(), build_pretty_printer(), replace=True)
GlassFragmentCommand()
GlassShaderCommand()
