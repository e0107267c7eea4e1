"""The package layout: no import loops, every module imports on its own, every package
ships, and the public names of the moved families (glfixed.glut ...) are what they were."""

from __future__ import annotations

import ast
import re
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
PACKAGE = REPO / "glfixed"

#: ``from glfixed.glut import *`` before glfixed/glut.py became the package glfixed/glut/
#: (recorded from that module: GLUT's functions, freeglut's constants, PyOpenGL's error names)
GLUT_STAR_NAMES = frozenset("""
    GLUTError GLUT_3_2_CORE_PROFILE GLUT_ACCUM GLUT_ACTION_CONTINUE_EXECUTION GLUT_ACTION_EXIT
    GLUT_ACTION_GLUTMAINLOOP_RETURNS GLUT_ACTION_ON_WINDOW_CLOSE GLUT_ACTIVE_ALT GLUT_ACTIVE_CTRL
    GLUT_ACTIVE_SHIFT GLUT_ALLOW_DIRECT_CONTEXT GLUT_ALPHA GLUT_API_VERSION GLUT_AUX GLUT_AUX1 GLUT_AUX2
    GLUT_AUX3 GLUT_AUX4 GLUT_BITMAP_8_BY_13 GLUT_BITMAP_9_BY_15 GLUT_BITMAP_HELVETICA_10
    GLUT_BITMAP_HELVETICA_12 GLUT_BITMAP_HELVETICA_18 GLUT_BITMAP_TIMES_ROMAN_10 GLUT_BITMAP_TIMES_ROMAN_24
    GLUT_BLUE GLUT_BORDERLESS GLUT_CAPTIONLESS GLUT_COMPATIBILITY_PROFILE GLUT_CORE_PROFILE
    GLUT_CREATE_NEW_CONTEXT GLUT_CURSOR_BOTTOM_LEFT_CORNER GLUT_CURSOR_BOTTOM_RIGHT_CORNER
    GLUT_CURSOR_BOTTOM_SIDE GLUT_CURSOR_CROSSHAIR GLUT_CURSOR_CYCLE GLUT_CURSOR_DESTROY
    GLUT_CURSOR_FULL_CROSSHAIR GLUT_CURSOR_HELP GLUT_CURSOR_INFO GLUT_CURSOR_INHERIT GLUT_CURSOR_LEFT_ARROW
    GLUT_CURSOR_LEFT_RIGHT GLUT_CURSOR_LEFT_SIDE GLUT_CURSOR_NONE GLUT_CURSOR_RIGHT_ARROW
    GLUT_CURSOR_RIGHT_SIDE GLUT_CURSOR_SPRAY GLUT_CURSOR_TEXT GLUT_CURSOR_TOP_LEFT_CORNER
    GLUT_CURSOR_TOP_RIGHT_CORNER GLUT_CURSOR_TOP_SIDE GLUT_CURSOR_UP_DOWN GLUT_CURSOR_WAIT GLUT_DEBUG
    GLUT_DEPTH GLUT_DEVICE_IGNORE_KEY_REPEAT GLUT_DEVICE_KEY_REPEAT GLUT_DIRECT_RENDERING
    GLUT_DISPLAY_MODE_POSSIBLE GLUT_DOUBLE GLUT_DOWN GLUT_ELAPSED_TIME GLUT_ENTERED
    GLUT_FORCE_DIRECT_CONTEXT GLUT_FORCE_INDIRECT_CONTEXT GLUT_FORWARD_COMPATIBLE GLUT_FULLY_COVERED
    GLUT_FULLY_RETAINED GLUT_FULL_SCREEN GLUT_GAME_MODE_ACTIVE GLUT_GAME_MODE_DISPLAY_CHANGED
    GLUT_GAME_MODE_HEIGHT GLUT_GAME_MODE_PIXEL_DEPTH GLUT_GAME_MODE_POSSIBLE GLUT_GAME_MODE_REFRESH_RATE
    GLUT_GAME_MODE_WIDTH GLUT_GREEN GLUT_GUARD_CALLBACKS GLUT_HAS_DIAL_AND_BUTTON_BOX GLUT_HAS_JOYSTICK
    GLUT_HAS_KEYBOARD GLUT_HAS_MOUSE GLUT_HAS_OVERLAY GLUT_HAS_SPACEBALL GLUT_HAS_TABLET GLUT_HIDDEN
    GLUT_INDEX GLUT_INIT_DISPLAY_MODE GLUT_INIT_FLAGS GLUT_INIT_MAJOR_VERSION GLUT_INIT_MINOR_VERSION
    GLUT_INIT_PROFILE GLUT_INIT_STATE GLUT_INIT_WINDOW_HEIGHT GLUT_INIT_WINDOW_WIDTH GLUT_INIT_WINDOW_X
    GLUT_INIT_WINDOW_Y GLUT_JOYSTICK_AXES GLUT_JOYSTICK_BUTTONS GLUT_JOYSTICK_BUTTON_A
    GLUT_JOYSTICK_BUTTON_B GLUT_JOYSTICK_BUTTON_C GLUT_JOYSTICK_BUTTON_D GLUT_JOYSTICK_POLL_RATE
    GLUT_KEY_ALT_L GLUT_KEY_ALT_R GLUT_KEY_BEGIN GLUT_KEY_CTRL_L GLUT_KEY_CTRL_R GLUT_KEY_DELETE
    GLUT_KEY_DOWN GLUT_KEY_END GLUT_KEY_F1 GLUT_KEY_F10 GLUT_KEY_F11 GLUT_KEY_F12 GLUT_KEY_F2 GLUT_KEY_F3
    GLUT_KEY_F4 GLUT_KEY_F5 GLUT_KEY_F6 GLUT_KEY_F7 GLUT_KEY_F8 GLUT_KEY_F9 GLUT_KEY_HOME GLUT_KEY_INSERT
    GLUT_KEY_LEFT GLUT_KEY_NUM_LOCK GLUT_KEY_PAGE_DOWN GLUT_KEY_PAGE_UP GLUT_KEY_REPEAT_DEFAULT
    GLUT_KEY_REPEAT_OFF GLUT_KEY_REPEAT_ON GLUT_KEY_RIGHT GLUT_KEY_SHIFT_L GLUT_KEY_SHIFT_R GLUT_KEY_UP
    GLUT_LAYER_IN_USE GLUT_LEFT GLUT_LEFT_BUTTON GLUT_LUMINANCE GLUT_MENU_IN_USE GLUT_MENU_NOT_IN_USE
    GLUT_MENU_NUM_ITEMS GLUT_MIDDLE_BUTTON GLUT_MULTISAMPLE GLUT_NORMAL GLUT_NORMAL_DAMAGED GLUT_NOT_VISIBLE
    GLUT_NO_RECOVERY GLUT_NUM_BUTTON_BOX_BUTTONS GLUT_NUM_DIALS GLUT_NUM_MOUSE_BUTTONS
    GLUT_NUM_SPACEBALL_BUTTONS GLUT_NUM_TABLET_BUTTONS GLUT_OVERLAY GLUT_OVERLAY_DAMAGED
    GLUT_OVERLAY_POSSIBLE GLUT_OWNS_JOYSTICK GLUT_PARTIALLY_RETAINED GLUT_RED GLUT_RENDERING_CONTEXT
    GLUT_RGB GLUT_RGBA GLUT_RIGHT_BUTTON GLUT_SCREEN_HEIGHT GLUT_SCREEN_HEIGHT_MM GLUT_SCREEN_WIDTH
    GLUT_SCREEN_WIDTH_MM GLUT_SINGLE GLUT_SRGB GLUT_STENCIL GLUT_STEREO GLUT_STROKE_MONO_ROMAN
    GLUT_STROKE_ROMAN GLUT_TRANSPARENT_INDEX GLUT_TRY_DIRECT_CONTEXT GLUT_UP GLUT_USE_CURRENT_CONTEXT
    GLUT_VIDEO_RESIZE_HEIGHT GLUT_VIDEO_RESIZE_HEIGHT_DELTA GLUT_VIDEO_RESIZE_IN_USE
    GLUT_VIDEO_RESIZE_POSSIBLE GLUT_VIDEO_RESIZE_WIDTH GLUT_VIDEO_RESIZE_WIDTH_DELTA GLUT_VIDEO_RESIZE_X
    GLUT_VIDEO_RESIZE_X_DELTA GLUT_VIDEO_RESIZE_Y GLUT_VIDEO_RESIZE_Y_DELTA GLUT_VISIBLE
    GLUT_WINDOW_ACCUM_ALPHA_SIZE GLUT_WINDOW_ACCUM_BLUE_SIZE GLUT_WINDOW_ACCUM_GREEN_SIZE
    GLUT_WINDOW_ACCUM_RED_SIZE GLUT_WINDOW_ALPHA_SIZE GLUT_WINDOW_BLUE_SIZE GLUT_WINDOW_BORDER_WIDTH
    GLUT_WINDOW_BUFFER_SIZE GLUT_WINDOW_COLORMAP_SIZE GLUT_WINDOW_CURSOR GLUT_WINDOW_DEPTH_SIZE
    GLUT_WINDOW_DOUBLEBUFFER GLUT_WINDOW_FORMAT_ID GLUT_WINDOW_GREEN_SIZE GLUT_WINDOW_HEADER_HEIGHT
    GLUT_WINDOW_HEIGHT GLUT_WINDOW_NUM_CHILDREN GLUT_WINDOW_NUM_SAMPLES GLUT_WINDOW_PARENT
    GLUT_WINDOW_RED_SIZE GLUT_WINDOW_RGBA GLUT_WINDOW_STENCIL_SIZE GLUT_WINDOW_STEREO GLUT_WINDOW_WIDTH
    GLUT_WINDOW_X GLUT_WINDOW_Y GLUT_XLIB_IMPLEMENTATION GLUTerror GlutError glutAddMenuEntry glutAddSubMenu
    glutAttachMenu glutBitmapCharacter glutBitmapHeight glutBitmapLength glutBitmapString glutBitmapWidth
    glutButtonBoxFunc glutChangeToMenuEntry glutChangeToSubMenu glutCloseFunc glutCreateMenu
    glutCreateWindow glutDestroyMenu glutDestroyWindow glutDetachMenu glutDeviceGet glutDialsFunc
    glutDisplayFunc glutEnterGameMode glutEntryFunc glutEstablishOverlay glutExtensionSupported
    glutForceJoystickFunc glutFullScreen glutFullScreenToggle glutGameModeGet glutGameModeString glutGet
    glutGetMenu glutGetMenuData glutGetModeValues glutGetModifiers glutGetProcAddress glutGetWindow
    glutGetWindowData glutHideOverlay glutHideWindow glutIconifyWindow glutIdleFunc glutIgnoreKeyRepeat
    glutInit glutInitContextFlags glutInitContextProfile glutInitContextVersion glutInitDisplayMode
    glutInitDisplayString glutInitWindowPosition glutInitWindowSize glutJoystickFunc glutKeyboardFunc
    glutKeyboardUpFunc glutLayerGet glutLeaveGameMode glutLeaveMainLoop glutMainLoop glutMainLoopEvent
    glutMenuDestroyFunc glutMenuStateFunc glutMenuStatusFunc glutMotionFunc glutMouseFunc glutMouseWheelFunc
    glutOverlayDisplayFunc glutPassiveMotionFunc glutPopWindow glutPositionWindow glutPostOverlayRedisplay
    glutPostRedisplay glutPostWindowOverlayRedisplay glutPostWindowRedisplay glutPushWindow
    glutRemoveMenuItem glutRemoveOverlay glutReportErrors glutReshapeFunc glutReshapeWindow glutSetCursor
    glutSetIconTitle glutSetKeyRepeat glutSetMenu glutSetMenuData glutSetOption glutSetWindow
    glutSetWindowData glutSetWindowTitle glutSetupVideoResizing glutShowOverlay glutShowWindow glutSolidCone
    glutSolidCube glutSolidCylinder glutSolidDodecahedron glutSolidIcosahedron glutSolidOctahedron
    glutSolidRhombicDodecahedron glutSolidSierpinskiSponge glutSolidSphere glutSolidTeapot
    glutSolidTetrahedron glutSolidTorus glutSpaceballButtonFunc glutSpaceballMotionFunc
    glutSpaceballRotateFunc glutSpecialFunc glutSpecialUpFunc glutStopVideoResizing glutStrokeCharacter
    glutStrokeHeight glutStrokeLength glutStrokeLengthf glutStrokeString glutStrokeWidth glutStrokeWidthf
    glutSwapBuffers glutTabletButtonFunc glutTabletMotionFunc glutTimerFunc glutUseLayer glutVideoPan
    glutVideoResize glutVideoResizeGet glutVisibilityFunc glutWMCloseFunc glutWarpPointer
    glutWindowStatusFunc glutWireCone glutWireCube glutWireCylinder glutWireDodecahedron glutWireIcosahedron
    glutWireOctahedron glutWireRhombicDodecahedron glutWireSierpinskiSponge glutWireSphere glutWireTeapot
    glutWireTetrahedron glutWireTorus
""".split())

#: the other names of the module glfixed.glut that code reads (the viewer, the capture host,
#: the tests' drivers), kept when the module became the package glfixed/glut/
GLUT_MODULE_NAMES = frozenset("""
    BACK Context FRONT FramebufferConfig HeadlessHost Host MOUSE_TOKEN MenuPick MenuSystem MouseEvent Script
    Session WindowHost _CHAR_TOKENS _SPECIAL_CODES _default_host _program_name _session _set _window_host
    display_mode_config host_factory parse_keys parse_menu_pick parse_mouse_event
""".split())


def module_names(package: Path = PACKAGE) -> list[str]:
    """Every module of the package, as dotted names (packages by their own name)."""
    names = []
    for path in sorted(package.rglob("*.py")):
        parts = list(path.relative_to(REPO).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts.pop()
        names.append(".".join(parts))
    return names


def _module_level_imports(body: list[ast.stmt]):
    """The import statements that run when the module is imported (not those in functions,
    nor those under ``if TYPE_CHECKING``)."""
    for node in body:
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            yield node
        elif isinstance(node, ast.If):
            if not (isinstance(node.test, ast.Name) and node.test.id == "TYPE_CHECKING"):
                yield from _module_level_imports(node.body)
                yield from _module_level_imports(node.orelse)
        elif isinstance(node, ast.Try):
            for block in (node.body, *(handler.body for handler in node.handlers), node.orelse, node.finalbody):
                yield from _module_level_imports(block)


def import_graph() -> dict[str, set[str]]:
    """module -> the glfixed modules its module-level imports name.  ``from P import x`` names
    the submodule ``P.x`` where there is one, else P itself (x is a name in P's namespace); the
    parent packages a submodule import initialises first are not counted: they are in
    ``sys.modules`` before the submodule runs, so only a name taken from them can loop."""
    modules = set(module_names())
    graph = {}
    for name in modules:
        path = REPO / (name.replace(".", "/") + ".py")
        is_package = not path.is_file()
        if is_package:
            path = REPO / name.replace(".", "/") / "__init__.py"
        package = name.split(".") if is_package else name.split(".")[:-1]
        edges = set()
        for node in _module_level_imports(ast.parse(path.read_text()).body):
            if isinstance(node, ast.Import):
                edges |= {alias.name for alias in node.names if alias.name in modules}
                continue
            base = node.module or ""
            if node.level:
                base = ".".join(package[: len(package) - node.level + 1] + ([base] if base else []))
            for alias in node.names:
                target = f"{base}.{alias.name}"
                edges.add(target if target in modules else base)
        graph[name] = {target for target in edges if target in modules and target != name}
    return graph


def import_loops(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan's algorithm)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    loops = []

    def visit(node: str) -> None:
        index[node] = low[node] = len(index)
        stack.append(node)
        for target in sorted(graph[node]):
            if target not in index:
                visit(target)
                low[node] = min(low[node], low[target])
            elif target in stack:
                low[node] = min(low[node], index[target])
        if low[node] == index[node]:
            component = []
            while True:
                member = stack.pop()
                component.append(member)
                if member == node:
                    break
            if len(component) > 1:
                loops.append(sorted(component))

    for node in sorted(graph):
        if node not in index:
            visit(node)
    return loops


def test_no_module_level_import_loops():
    graph = import_graph()
    assert len(graph) > 100  # the walk found the package
    assert import_loops(graph) == []


def test_the_loop_finder_finds_a_loop():
    assert import_loops({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert import_loops({"a": {"b"}, "b": set()}) == []


def _import_each_first(names: list[str]) -> str:
    """Import each module in a subprocess with no glfixed module loaded before it; the failures."""
    script = (
        "import importlib, sys, traceback\n"
        "for name in sys.argv[1:]:\n"
        "    for loaded in [m for m in sys.modules if m == 'glfixed' or m.startswith('glfixed.')]:\n"
        "        del sys.modules[loaded]\n"
        "    try:\n"
        "        importlib.import_module(name)\n"
        "    except BaseException:\n"
        "        print(name, traceback.format_exc(), sep=': ')\n"
    )
    result = subprocess.run([sys.executable, "-c", script, *names], capture_output=True, text=True,
                            cwd=REPO, timeout=300)
    return result.stdout + (result.stderr if result.returncode else "")


def test_the_families_modules_each_import_first():
    """Each module of the GLUT, testing and command-line families (and the glfixed.glut,
    glfixed.testing, glfixed.bench paths) imports with nothing of glfixed loaded before it."""
    names = [name for name in module_names() if name.startswith(("glfixed.glut", "glfixed.testing", "glfixed.cli"))]
    names += ["glfixed.bench", "glfixed.renderer", "glfixed.batch", "glfixed.__main__"]
    assert "glfixed.glut" in names and "glfixed.testing" in names
    assert _import_each_first(names) == ""


def test_a_failing_import_is_reported():
    assert "ModuleNotFoundError" in _import_each_first(["glfixed.no_such_module"])


def test_glut_star_exports_what_it_exported():
    namespace: dict = {}
    exec("from glfixed.glut import *", namespace)
    del namespace["__builtins__"]
    assert set(namespace) == GLUT_STAR_NAMES


def test_glut_keeps_its_module_names():
    import glfixed.errors
    import glfixed.glut

    assert [name for name in sorted(GLUT_MODULE_NAMES) if not hasattr(glfixed.glut, name)] == []
    assert glfixed.glut.GlutError is glfixed.errors.GlutError


def _setuptools_packages() -> set[str]:
    text = (REPO / "pyproject.toml").read_text()
    listed = re.search(r"^\[tool\.setuptools\]$.*?^packages = \[(.*?)\]", text, re.S | re.M)
    assert listed, "pyproject.toml: no [tool.setuptools] packages list"
    return set(re.findall(r'"([\w.]+)"', listed.group(1)))


def test_pyproject_lists_every_package():
    """A non-editable install ships the packages pyproject.toml lists, and only those (every
    folder of modules: glfixed/tracker/ has no ``__init__.py``)."""
    packages = {".".join(module.parent.relative_to(REPO).parts) for module in PACKAGE.rglob("*.py")}
    assert _setuptools_packages() == packages | {"glfixed.shaders"}


def test_the_benchmark_runs_by_its_old_and_new_names():
    """``python -m glfixed.bench`` (README, users' command lines) and ``python -m
    glfixed.cli.bench`` (``make bench``) are the same command."""
    for module in ("glfixed.bench", "glfixed.cli.bench"):
        result = subprocess.run([sys.executable, "-m", module, "--help"], capture_output=True, text=True,
                                cwd=REPO, timeout=120)
        assert result.returncode == 0 and "--memory-frames" in result.stdout, result.stdout + result.stderr
