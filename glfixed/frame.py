"""The frame: plain, backend-neutral data that the state tracker hands to a backend.

A :class:`Frame` is an ordered list of commands (:class:`Clear`, :class:`Draw`,
:class:`SwapBuffers`, :class:`Accum`, and the window-space :class:`PixelRect` and
:class:`CopyPixels` of glBitmap, glDrawPixels and glCopyPixels); a backend's framebuffer
has the buffers of a :class:`FramebufferConfig`.  Each :class:`Draw` carries a :class:`RenderState`, an
immutable snapshot of every piece of fixed-function state that affects how the
draw looks, plus its matrices and vertex arrays.  Snapshots are shared between
draws while the state does not change, so a backend may cache work (programs,
uniform blocks) by ``id(state)`` or, better, by ``state`` itself (it is hashable
through :attr:`RenderState.serial`).

Conventions, the same for every backend:

* Matrices are 4x4 ``float64`` arrays in column-vector convention
  (``eye = modelview @ obj``), i.e. the transpose of GL's column-major memory.
* Light positions and spot directions are already in eye space (they were
  transformed by the modelview current at the ``glLight`` call).
* Colours are RGBA floats; no clamping has been applied to user input
  (GL clamps only results).
* Vertex arrays are ``float32``: position (N, 4), normal (N, 3), color (N, 4),
  texcoord (N, 4).  ``indices`` (uint32) list whole primitives of
  ``vertices_per_primitive`` vertices each, and triangles keep the winding
  of the primitive they came from.  When the state is ``GL_FLAT`` the
  **provoking vertex is the last vertex of every primitive** (flat quads are
  split along b-d so both halves end on the quad's provoking vertex); smooth
  quads split along a-c, as Mesa does, where no provoking vertex matters.
* Enum-valued fields hold the GL enum (``GL_FLAT``, ``GL_LESS``, ...), from
  :mod:`glfixed.constants`.
* Polygon modes (GL 2.1 section 3.5.4).  When a face's mode is not ``GL_FILL``,
  a TRIANGLES draw carries :attr:`Draw.edge_flags` (per index: the edge from this
  corner to the next corner of its triangle is a boundary edge of the polygon it
  came from, and the corner starts it) and :attr:`Draw.stipple_restart` (per
  triangle: it starts a polygon), and quads split along b-d whatever the
  shading, as Mesa's draw module splits the polygons it does not fill.  A
  triangle drawn as lines draws its boundary edges in the order c2->c0, c0->c1,
  c1->c2, one connected line for stippling; drawn as points, its flagged corners
  in the order c0, c1, c2.  So a polygon's outline is one loop: it starts at d
  for a quad (d, a, b, c, d), at the last vertex of a triangle and at the first
  vertex of a GL_POLYGON, where Mesa starts it.  Facing, culling, two-sided
  lighting and the flat colour come from the triangle, whatever its mode; a
  zero-area triangle counts as front-facing (its edges are drawn) unless culling
  is on, which removes it (measured on Mesa 22.3.6).
* Clipping a polygon drawn as lines or points (triangle by triangle): the edges
  along a user clip plane are boundary edges (GL 2.1 section 2.12), those along
  the view volume are not (so no outline runs along the window's border; Mesa and
  NVIDIA do the same); the vertex where the polygon comes back in keeps the flag
  of the edge it cuts.  A triangle that clipping cuts is outlined from its first
  remaining corner and restarts the stipple counter, as in Mesa.
* Line stipple (GL 2.1 section 3.4.2), when enabled: a LINES draw carries
  :attr:`Draw.stipple_restart` (per segment: the counter restarts there); a
  segment that does not restart continues the previous one and starts at its
  last vertex.  The counter runs over clipped segments in window space and
  advances by ceil(max(|dx|, |dy|)) per segment, as Mesa counts; a fragment at
  major-axis distance d from the segment's start (where the line leaves the
  fragment's diamond) takes bit ((counter + ceil(d) - 1) / factor) mod 16.
  Within a draw, a triangle drawn filled or as points also restarts it.
* ``clip_planes`` are in eye space (multiplied by the inverse modelview current at
  the glClipPlane call); a point is kept where dot(plane, eye position) >= 0.
* Polygon offset: o = factor * m + units * :data:`POLYGON_OFFSET_R`, m the
  larger of |dz/dx| and |dz/dy| of the triangle in window space (GL 2.1 section
  3.5.5 allows it in place of the gradient's length; Mesa uses it), added to the
  depth of each polygon rasterized in a mode whose offset is enabled.

Nothing here calls GL; nothing here knows which backend will consume it.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

import numpy as np

from glfixed.constants import GL_ALWAYS, GL_BACK_LEFT, GL_FILL, GL_FRONT_LEFT, GL_KEEP, GL_LINE, GL_POINT
from glfixed.pixel_transfer import PixelTransfer

Color = tuple[float, float, float, float]
Vec3 = tuple[float, float, float]
Vec4 = tuple[float, float, float, float]

_serials = itertools.count(1)

#: the r of glPolygonOffset for the 24-bit depth buffer every backend renders into:
#: 2 / (2^24 - 1), twice the depth step, the value Mesa's llvmpipe uses (measured:
#: units = 1 moves a slanted polygon's depth by two steps)
POLYGON_OFFSET_R = 2.0 / (2**24 - 1)


@dataclass(frozen=True)
class LightState:
    """One light source, with its position and spot direction in eye space."""

    enabled: bool
    ambient: Color
    diffuse: Color
    specular: Color
    position: Vec4
    spot_direction: Vec3
    spot_exponent: float
    spot_cutoff: float
    constant_attenuation: float
    linear_attenuation: float
    quadratic_attenuation: float

    @property
    def directional(self) -> bool:
        return self.position[3] == 0.0

    @property
    def spot(self) -> bool:
        return self.spot_cutoff != 180.0

    @property
    def attenuated(self) -> bool:
        return not self.directional and (
            self.constant_attenuation != 1.0
            or self.linear_attenuation != 0.0
            or self.quadratic_attenuation != 0.0
        )


@dataclass(frozen=True)
class MaterialState:
    """The material of one face (front or back)."""

    ambient: Color
    diffuse: Color
    specular: Color
    emission: Color
    shininess: float


@dataclass(frozen=True)
class TextureImage:
    """One mipmap level: ``data`` is (height, width, channels) float32 in [0, 1],
    row 0 at t = 0 (GL order); channels follow the base format
    (1 for ALPHA/LUMINANCE/INTENSITY, 2 for LUMINANCE_ALPHA, 3 RGB, 4 RGBA)."""

    data: np.ndarray


@dataclass(frozen=True)
class CombineState:
    """GL_COMBINE's texture function of one unit (GL 2.1 section 3.8.13, tables 3.20-3.21).

    ``rgb`` and ``alpha`` are the functions (GL_REPLACE, GL_MODULATE, GL_ADD, GL_ADD_SIGNED,
    GL_INTERPOLATE, GL_SUBTRACT; GL_DOT3_RGB/GL_DOT3_RGBA for ``rgb`` only); each argument n
    has a source (GL_TEXTURE, GL_TEXTUREi, GL_CONSTANT, GL_PRIMARY_COLOR, GL_PREVIOUS) and an
    operand (GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA; the
    alpha operands only the last two).  The scales are 1, 2 or 4.
    """

    rgb: int
    alpha: int
    rgb_sources: tuple[int, int, int]
    alpha_sources: tuple[int, int, int]
    rgb_operands: tuple[int, int, int]
    alpha_operands: tuple[int, int, int]
    rgb_scale: float = 1.0
    alpha_scale: float = 1.0


@dataclass(frozen=True)
class TextureState:
    """The texture that applies to a draw on one unit (a complete texture object,
    enabled), with that unit's texture environment.

    ``target`` is GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D or GL_TEXTURE_CUBE_MAP.
    ``levels`` holds the base level first; only levels needed by the min filter are
    present and all are consistent (the tracker checked completeness).  A level's data
    is (1, width, c) for 1D, (height, width, c) for 2D, (depth, height, width, c) for 3D
    and (6, size, size, c) for a cube map (faces in the order +X, -X, +Y, -Y, +Z, -Z).
    ``name`` and ``version`` identify the texture object and its contents, so a
    backend can cache its upload.  ``combine`` is set when ``env_mode`` is GL_COMBINE.
    The level of detail is lambda + lod_bias, clamped to [min_lod, max_lod] (GL 2.1
    section 3.8.8).
    """

    target: int
    name: int
    version: int
    base_format: int
    levels: tuple[TextureImage, ...]
    wrap_s: int
    wrap_t: int
    min_filter: int
    mag_filter: int
    border_color: Color
    env_mode: int
    env_color: Color
    wrap_r: int = 0x2901  # GL_REPEAT
    min_lod: float = -1000.0
    max_lod: float = 1000.0
    #: the level-of-detail bias: the texture object's GL_TEXTURE_LOD_BIAS plus the unit's
    #: (glTexEnv(GL_TEXTURE_FILTER_CONTROL, ...)), clamped to +-GL_MAX_TEXTURE_LOD_BIAS
    lod_bias: float = 0.0
    combine: CombineState | None = None


@dataclass(frozen=True)
class TexGenState:
    """Texture coordinate generation for one coordinate (S, T, R or Q).

    ``eye_plane`` was multiplied by the inverse modelview current at the
    glTexGen call, as GL does.
    """

    enabled: bool
    mode: int
    object_plane: Vec4
    eye_plane: Vec4


@dataclass(frozen=True)
class TextureUnit:
    """One texture unit of GL 1.3 multitexture: its texture (None: no texture applies
    there) and its texgen state (empty: none enabled)."""

    texture: TextureState | None = None
    texgen: tuple[TexGenState, ...] = ()


@dataclass(frozen=True)
class StencilFace:
    """The stencil test and operations for one facing (GL 2.1 section 4.1.5).

    ``ref`` is already clamped to [0, 2^s - 1] for the framebuffer's s stencil
    bits; the masks are as given (a backend uses their low s bits).  Points,
    lines and front-facing polygons use the front face's, back-facing polygons
    the back face's.
    """

    func: int = GL_ALWAYS
    ref: int = 0
    value_mask: int = 0xFF
    fail: int = GL_KEEP
    depth_fail: int = GL_KEEP
    depth_pass: int = GL_KEEP
    writemask: int = 0xFF


@dataclass(frozen=True)
class RenderState:
    """Every piece of state that affects how a draw looks."""

    # lighting
    lighting: bool
    lights: tuple[LightState, ...]
    light_model_ambient: Color
    local_viewer: bool
    two_side: bool
    separate_specular: bool
    specular_model: int  # GL_BLINN_GLFIXED or GL_PHONG_REFLECTION_GLFIXED
    front_material: MaterialState
    back_material: MaterialState
    color_material: bool
    color_material_face: int
    color_material_mode: int
    normalize: bool
    rescale_normal: bool
    shade_model: int  # GL_FLAT, GL_SMOOTH or GL_PER_FRAGMENT_GLFIXED
    # rasterization and per-fragment operations
    viewport: tuple[int, int, int, int]
    cull_face: bool
    cull_face_mode: int
    front_face: int
    depth_test: bool
    depth_func: int
    depth_mask: bool
    blend: bool
    blend_src: int
    blend_dst: int
    point_size: float
    line_width: float
    # fog (GL 2.1 section 3.10) and the alpha test (4.1.4)
    fog: bool
    fog_mode: int  # GL_LINEAR, GL_EXP or GL_EXP2
    fog_density: float
    fog_start: float
    fog_end: float
    fog_color: Color
    alpha_test: bool
    alpha_func: int  # a comparison, GL_NEVER .. GL_ALWAYS
    alpha_ref: float  # clamped to [0, 1]
    # texturing (None: texturing off or the bound texture is incomplete)
    texture: TextureState | None = None
    texgen: tuple[TexGenState, ...] = ()
    # bump mapping extension: the height map (a TextureState) and its scale
    bump_map: TextureState | None = None
    bump_scale: float = 1.0
    # per-fragment operations and the colour buffers written (GL 2.1 sections 4.1-4.2);
    # the tracker already turned tests off whose buffer the framebuffer lacks
    color_mask: tuple[bool, bool, bool, bool] = (True, True, True, True)
    scissor_test: bool = False
    scissor_box: tuple[int, int, int, int] = (0, 0, 0, 0)
    stencil_test: bool = False
    stencil_front: StencilFace = StencilFace()
    stencil_back: StencilFace = StencilFace()
    #: the glLogicOp operation while GL_COLOR_LOGIC_OP is enabled (blending is then off), else None
    logic_op: int | None = None
    #: the colour buffers drawn into (FRONT, BACK; () for GL_NONE); None: the framebuffer's default
    draw_buffers: tuple[int, ...] | None = None
    #: GL_MULTISAMPLE (has an effect on multisampled framebuffers only)
    multisample: bool = True
    #: glDepthRange (near, far): window z = near + (far - near) * (z_ndc + 1) / 2
    depth_range: tuple[float, float] = (0.0, 1.0)
    # polygon rasterization (GL 2.1 sections 3.5.4-3.5.6), line stipple (3.4.2), clip planes (2.12)
    polygon_mode_front: int = GL_FILL
    polygon_mode_back: int = GL_FILL
    polygon_offset_factor: float = 0.0
    polygon_offset_units: float = 0.0
    polygon_offset_fill: bool = False
    polygon_offset_line: bool = False
    polygon_offset_point: bool = False
    #: when GL_POLYGON_STIPPLE is enabled: 32 rows, window row y % 32 first at the bottom,
    #: bit x % 32 of a row (1 << x) set where fragments are kept
    polygon_stipple: tuple[int, ...] | None = None
    #: when GL_LINE_STIPPLE is enabled: (repeat factor 1..256, 16-bit pattern)
    line_stipple: tuple[int, int] | None = None
    #: the eye-space planes of the enabled GL_CLIP_PLANEi, in index order
    clip_planes: tuple[Vec4, ...] = ()
    #: texture units 1, 2, ... (GL 1.3 multitexture; unit 0 is ``texture`` and ``texgen``), up
    #: to the last unit that textures; each applies to the previous one's result in order
    texture_units: tuple[TextureUnit, ...] = ()
    #: GL_COLOR_SUM (GL 1.4) with lighting off: the vertices' secondary colour
    #: (:attr:`Draw.secondary_color`) is added after texturing (lighting always adds its own)
    color_sum: bool = False
    #: GL_FOG_COORD_SRC is GL_FOG_COORD: fog uses the vertices' :attr:`Draw.fog_coord`
    #: instead of the eye-plane distance
    fog_coord_source: bool = False
    #: the multisample fragment operations in effect (GL 2.1 section 4.1.3): enabled, with
    #: GL_MULTISAMPLE on a multisampled framebuffer (else False); glSampleCoverage's value
    #: (clamped to [0, 1]) and invert.  With alpha-to-one in effect ``alpha_test`` is what
    #: the test does to alpha 1 (off, or GL_NEVER)
    sample_alpha_to_coverage: bool = False
    sample_alpha_to_one: bool = False
    sample_coverage: bool = False
    sample_coverage_value: float = 1.0
    sample_coverage_invert: bool = False
    #: the snapshot this one equals in every field but ``front_material``,
    #: ``back_material`` and the lights' colours (see :meth:`with_values`); None for a
    #: snapshot taken afresh.
    #: Not an init field: ``dataclasses.replace`` makes a snapshot with no base.
    base: RenderState | None = field(default=None, init=False, compare=False, repr=False)
    #: unique per snapshot; equal serials mean equal state
    serial: int = field(default_factory=lambda: next(_serials), compare=False, init=False)

    def __hash__(self) -> int:
        return self.serial

    def __eq__(self, other: object) -> bool:
        return isinstance(other, RenderState) and other.serial == self.serial

    def material(self, back: bool = False) -> MaterialState:
        return self.back_material if back else self.front_material

    def polygon_mode(self, back: bool = False) -> int:
        """GL_POINT, GL_LINE or GL_FILL: how polygons of that facing are rasterized."""
        return self.polygon_mode_back if back else self.polygon_mode_front

    @property
    def unfilled(self) -> bool:
        """Some polygons are drawn as lines or points."""
        return self.polygon_mode_front != GL_FILL or self.polygon_mode_back != GL_FILL

    def offset_enabled(self, mode: int) -> bool:
        """Whether polygon offset applies to polygons rasterized in ``mode``."""
        return {GL_POINT: self.polygon_offset_point, GL_LINE: self.polygon_offset_line}.get(mode, self.polygon_offset_fill)

    def with_values(self, front_material: MaterialState, back_material: MaterialState,
                    lights: tuple[LightState, ...]) -> RenderState:
        """A new snapshot (a new serial) equal to this one but for the materials and
        ``lights``, which differ from this one's in their colours at most (the caller's
        promise: ambient, diffuse and specular are numbers no program depends on).

        Its ``base`` is this one's base, or this one: snapshots with the same base differ
        in those numbers only, so a backend may keep whatever it derived from the rest
        (the program, the raster state) and pass the numbers per draw.  Every other field
        is carried over as it is, whoever added it.
        """
        new = object.__new__(RenderState)
        new.__dict__.update(self.__dict__)  # a frozen dataclass: fill it as __init__ would
        new.__dict__.update(front_material=front_material, back_material=back_material, lights=lights,
                            base=self.base or self, serial=next(_serials))
        return new

    @property
    def units(self) -> tuple[TextureUnit, ...]:
        """Every texture unit up to the last that textures, unit 0 first."""
        return (TextureUnit(self.texture, self.texgen), *self.texture_units)

    @property
    def textured(self) -> bool:
        """Some unit applies a texture."""
        return self.texture is not None or any(u.texture is not None for u in self.texture_units)

    @property
    def uses_secondary_color(self) -> bool:
        """The vertices' secondary colours reach the colour sum (lighting off, GL_COLOR_SUM on)."""
        return self.color_sum and not self.lighting

    @property
    def uses_fog_coord(self) -> bool:
        """Fog takes the vertices' fog coordinates."""
        return self.fog and self.fog_coord_source


POINTS, LINES, TRIANGLES = 1, 2, 3


@dataclass
class Draw:
    """One batch of primitives drawn with one state and one set of matrices."""

    state: RenderState
    modelview: np.ndarray
    projection: np.ndarray
    texture_matrix: np.ndarray
    position: np.ndarray  # (N, 4) float32, object space
    normal: np.ndarray  # (N, 3) float32, object space
    color: np.ndarray  # (N, 4) float32
    texcoord: np.ndarray  # (N, 4) float32
    vertices_per_primitive: int  # POINTS, LINES or TRIANGLES
    indices: np.ndarray  # (M * vertices_per_primitive,) uint32
    #: set by the scene API for meshes whose arrays never change, so a
    #: backend may keep their upload (None: upload every time)
    cache_key: object = None
    #: TRIANGLES with a face not filled: (M * 3,) bool per index, the edge from this
    #: corner to the next is a boundary edge (see the module docstring); None: all are
    edge_flags: np.ndarray | None = None
    #: (M,) bool per primitive, the line stipple counter restarts here; None: at every one
    stipple_restart: np.ndarray | None = None
    #: the texture matrices of units 1, 2, ... (unit 0's is ``texture_matrix``), one per
    #: entry of ``state.texture_units``
    texture_matrices: tuple[np.ndarray, ...] = ()
    #: texture coordinates (N, 4) float32 of units 1, 2, ...: one per entry of
    #: ``state.texture_units``, None where that unit applies no texture
    texcoords: tuple[np.ndarray | None, ...] = ()
    #: (N, 4) float32 secondary colours, when ``state.uses_secondary_color`` (else None)
    secondary_color: np.ndarray | None = None
    #: (N,) float32 fog coordinates, when ``state.uses_fog_coord`` (else None)
    fog_coord: np.ndarray | None = None

    @property
    def primitive_count(self) -> int:
        return len(self.indices) // self.vertices_per_primitive

    def unit_texcoord(self, unit: int) -> np.ndarray:
        """The texture coordinates of ``unit`` (0: ``texcoord``)."""
        return self.texcoord if unit == 0 else self.texcoords[unit - 1]

    def unit_texture_matrix(self, unit: int) -> np.ndarray:
        """The texture matrix of ``unit`` (0: ``texture_matrix``)."""
        return self.texture_matrix if unit == 0 else self.texture_matrices[unit - 1]


@dataclass(frozen=True)
class Clear:
    """glClear: clear the colour, depth and/or stencil buffers (None leaves one alone).

    The tracker already applied glDepthMask (a masked depth buffer is None here).
    The colour channels in ``color_mask``, the stencil bits in ``stencil_mask``,
    the colour buffers in ``draw_buffers`` (None: the framebuffer's default) and
    the pixels inside ``scissor`` (x, y, width, height; None: all) are cleared;
    nothing else applies (GL 2.1 section 4.2.3).  ``accum`` clears the accumulation
    buffer (values in [-1, 1]).
    """

    color: Color | None
    depth: float | None
    stencil: int | None = None
    color_mask: tuple[bool, bool, bool, bool] = (True, True, True, True)
    stencil_mask: int = 0xFF
    scissor: tuple[int, int, int, int] | None = None
    draw_buffers: tuple[int, ...] | None = None
    accum: Color | None = None


@dataclass(frozen=True)
class Accum:
    """glAccum (GL 2.1 section 4.2.4), with a float32 RGBA accumulation buffer A and the
    colour buffer C read as floats in [0, 1]:
    GL_ACCUM A += value * C; GL_LOAD A = value * C; GL_ADD A += value; GL_MULT A *= value;
    GL_RETURN C = clamp(value * A), converted to the colour buffer's fixed point.
    C is the colour buffer ``read_buffer`` (glReadBuffer's; None: the framebuffer's
    default); GL_RETURN writes the buffers ``draw_buffers`` (None: the default one)
    through ``color_mask``; every operation changes only the pixels inside ``scissor``
    (x, y, width, height; None: all).
    The accumulation buffer starts at 0 and is dropped when the framebuffer is resized."""

    op: int
    value: float
    read_buffer: int | None = None
    draw_buffers: tuple[int, ...] | None = None
    color_mask: tuple[bool, bool, bool, bool] = (True, True, True, True)
    scissor: tuple[int, int, int, int] | None = None


@dataclass(frozen=True)
class SwapBuffers:
    """The back colour buffer becomes the front one (glutSwapBuffers on a
    double-buffered framebuffer); the back buffer keeps its contents, as Mesa's do."""


#: the colour buffers of a framebuffer, by their GL names (glfixed has no stereo)
FRONT = GL_FRONT_LEFT
BACK = GL_BACK_LEFT


@dataclass(frozen=True)
class FramebufferConfig:
    """The buffers a framebuffer has: what ``create_context`` or a GLUT display mode asked for.

    ``depth_bits`` 0, 24 or 32; ``stencil_bits`` 0 or 8 (8 only beside 0 or 24 depth
    bits: the buffers are one packed depth-stencil buffer); ``samples`` 0 or 4 (4x
    multisampling, the only count llvmpipe offers).
    """

    double: bool = False
    alpha: bool = True
    depth_bits: int = 24
    stencil_bits: int = 8
    samples: int = 0
    #: an accumulation buffer (float32 RGBA) for glAccum
    accum: bool = False

    def __post_init__(self) -> None:
        if self.depth_bits not in (0, 24, 32):
            raise ValueError(f"depth buffer of {self.depth_bits} bits: glfixed offers 0, 24 or 32")
        if self.stencil_bits not in (0, 8):
            raise ValueError(f"stencil buffer of {self.stencil_bits} bits: glfixed offers 0 or 8")
        if self.stencil_bits and self.depth_bits == 32:
            raise ValueError("an 8-bit stencil buffer comes with a 24-bit depth buffer, not a 32-bit one")
        if self.samples not in (0, 4):
            raise ValueError(f"{self.samples} samples: glfixed offers 0 (no multisampling) or 4")

    @property
    def color_buffers(self) -> tuple[int, ...]:
        """FRONT, and BACK when double-buffered."""
        return (FRONT, BACK) if self.double else (FRONT,)

    @property
    def default_buffer(self) -> int:
        """The initial draw and read buffer: BACK when double-buffered, else FRONT."""
        return BACK if self.double else FRONT


#: what a :class:`PixelRect` carries per pixel (GL 2.1 sections 3.6, 3.7)
PIXELS_COLOR, PIXELS_BITMAP, PIXELS_DEPTH, PIXELS_STENCIL = "color", "bitmap", "depth", "stencil"


@dataclass(frozen=True)
class RasterFragment:
    """The current raster position's data that every fragment of a pixel rectangle or
    bitmap takes (GL 2.1 sections 2.13, 3.6.5, 3.7): window depth, colour (clamped,
    the lit front colour when lighting was on at glRasterPos), texture coordinates
    (after texgen and the texture matrix) and the raster distance, the fog
    coordinate.  (The raster secondary colour is not added to these fragments, as on
    Mesa: measured.)"""

    z: float
    color: Color
    texcoord: Vec4
    fog_coord: float
    #: the texture coordinates of units 1, 2, ... (unit 0's are ``texcoord``)
    texcoords: tuple[Vec4, ...] = ()

    def unit_texcoord(self, unit: int) -> Vec4:
        if unit == 0:
            return self.texcoord
        return self.texcoords[unit - 1] if unit - 1 < len(self.texcoords) else (0.0, 0.0, 0.0, 1.0)


@dataclass
class PixelRect:
    """A window-space rectangle of fragments: glBitmap, glDrawPixels (and a
    glCopyPixels once its pixels are read).

    The rectangle's lower-left corner is the integer pixel corner ``(x, y)`` (the
    tracker already rounded the raster position as GL and Mesa do); image column
    ``n``, row ``m`` covers the pixels whose centres lie in
    ``[x + zoom_x n, x + zoom_x (n+1)) x [y + zoom_y m, y + zoom_y (m+1))`` (either
    order for a negative zoom).  ``data`` holds, row 0 at the bottom:

    * ``PIXELS_COLOR``: (h, w, 4) float32 RGBA, after pixel transfer, clamped to [0, 1];
      the fragments' colours;
    * ``PIXELS_BITMAP``: (h, w) bool; a fragment where True, in the raster colour;
    * ``PIXELS_DEPTH``: (h, w) float32 depths in [0, 1]; fragments in the raster colour;
    * ``PIXELS_STENCIL``: (h, w) uint8 stencil indices, after shift, offset and map,
      masked to the stencil buffer's bits.

    Every fragment carries ``raster`` (the raster position's depth, colour, texture
    coordinates, fog coordinate; depth draws replace the depth) and then goes
    through texturing, fog and the per-fragment operations of ``state``, as a
    primitive's fragments do.  Culling, lighting, shading and texgen do not apply.
    A stencil rectangle's fragments meet the scissor test alone and write their
    indices through the front stencil writemask, to every sample (GL 2.1 section 4.3.1).
    """

    state: RenderState
    kind: str
    x: int
    y: int
    zoom: tuple[float, float]
    data: np.ndarray
    raster: RasterFragment

    @property
    def width(self) -> int:
        return int(self.data.shape[1])

    @property
    def height(self) -> int:
        return int(self.data.shape[0])


@dataclass(frozen=True)
class CopyPixels:
    """glCopyPixels: read the ``source`` block (x, y, width, height, window coordinates)
    of the colour buffer ``buffer`` (``PIXELS_COLOR``), the depth (``PIXELS_DEPTH``) or the stencil
    (``PIXELS_STENCIL``, sample 0 of a multisampled one) buffer as it stands when the command
    runs, apply ``transfer`` (scale, bias, maps; shift, offset, map and the mask to the buffer's
    bits for indices), and draw the result as a
    :class:`PixelRect` of that kind at ``(x, y)`` with ``zoom``.  Source pixels outside
    the framebuffer read as 0, as glReadPixels reads them (GL leaves them undefined)."""

    state: RenderState
    kind: str
    source: tuple[int, int, int, int]
    x: int
    y: int
    zoom: tuple[float, float]
    raster: RasterFragment
    transfer: PixelTransfer
    #: the colour buffer read (FRONT or BACK: GL_READ_BUFFER at the call)
    buffer: int = GL_FRONT_LEFT


@dataclass
class Frame:
    """Commands in the order they were issued."""

    width: int
    height: int
    commands: list[Clear | Draw | SwapBuffers | Accum | PixelRect | CopyPixels] = field(default_factory=list)
    #: texture names glDeleteTextures freed since the last frame: a backend drops
    #: what it cached for them (a later texture may reuse the name)
    deleted_textures: tuple[int, ...] = ()

    @property
    def draws(self) -> list[Draw]:
        return [c for c in self.commands if isinstance(c, Draw)]
