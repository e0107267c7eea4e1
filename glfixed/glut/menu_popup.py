"""GLUT's pop-up menus in a window: where they open, what the pointer does to
them, and their pictures.

freeglut 3.4's rules (``fg_menu.c``), with the pop-ups drawn inside the window
over the program's picture instead of in windows of their own:

* Pressing a button that has a menu attached (and no menu is open) opens that
  menu with its top-left corner at the pointer, moved left/up by its own size
  where it would leave the window; the status callbacks see
  ``GLUT_MENU_IN_USE``.  The press does not reach the program's mouse callback.
* While a menu is open, pointer motion only highlights: the entry under the
  pointer is highlighted, a submenu opens when its entry is highlighted (to the
  right of its menu, or to the left where the window ends) and closes when
  another entry of that menu is.  The program's motion callbacks see none of it.
* A button press or release over an entry chooses it: the menus close
  (``GLUT_MENU_NOT_IN_USE``) and the menu's callback gets the entry's value.
  Over a submenu's entry nothing happens; a release elsewhere does nothing (so
  a click opens a menu and leaves it open); a press elsewhere closes the menus,
  and opens the button's menu again at the pointer if that button has one.
  These events do not reach the program either, but the release that follows
  a press that chose an entry or closed the menus does, as in freeglut.
* Escape closes the menus (glfixed's addition: freeglut passes every key on).

A button event goes to the menu under the pointer (the one drawn on top);
freeglut on X11 gives the release of a press that opened the menu to the
top-level menu instead, so there a drag that ends on a submenu's entry chooses
nothing; here it chooses that entry.

The pictures follow freeglut's: a 2-pixel bevel (white top and left, 50% grey
bottom and right), a 70% grey body, the highlighted entry on white, black
labels, a black triangle at the right of an entry that opens a submenu; entries
are freeglut's Helvetica-18 line (23 pixels) plus 2 apart, the labels in freeglut's
Helvetica-18 bitmap font.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from glfixed.glut.fonts import GLUT_BITMAP_HELVETICA_18, BitmapFont
from glfixed.glut.fonts import _codes as glyph_codes
from glfixed.glut.menus import MENU_BUTTONS, Menu, MenuEntry, MenuPick, MenuSystem, find_entry

BORDER = 2  # FREEGLUT_MENU_BORDER
FONT_HEIGHT = 23  # glutBitmapHeight(GLUT_BITMAP_HELVETICA_18), freeglut's menu font on X11
ENTRY_HEIGHT = FONT_HEIGHT + BORDER

FORE = (0, 0, 0)
BACK = (178, 178, 178)  # 0.70 as GL stores it: rint(0.7f * 255)
HIGHLIGHT_BACK = (255, 255, 255)
BEVEL_LIGHT = (255, 255, 255)
BEVEL_DARK = (128, 128, 128)  # 0.5


class MenuFont:
    """The labels' font: freeglut's own, ``GLUT_BITMAP_HELVETICA_18``, each glyph placed
    as glBitmap places it (its origin ``xorig``, ``yorig`` on the pen position)."""

    def __init__(self, font: BitmapFont | None = None) -> None:
        self.font = font if font is not None else GLUT_BITMAP_HELVETICA_18

    def width(self, text: str) -> int:
        """The advance of ``text`` in pixels (``glutBitmapLength``)."""
        return sum(self.font.glyphs[code].advance for code in glyph_codes(text))

    def draw(self, draw: Any, x: int, baseline: int, text: str) -> None:
        """Draw ``text`` in black with its baseline at row ``baseline`` (rows grow downwards)."""
        points = []
        for code in glyph_codes(text):
            glyph = self.font.glyphs[code]
            rows, cols = np.nonzero(glyph.image)  # row 0 is the glyph's bottom
            # glBitmap puts the glyph's bottom row at floor(window y - yorig): one row above
            # the baseline row plus yorig when rows grow downwards
            left, bottom = x - int(self.font.xorig), baseline + int(self.font.yorig) - 1
            points.extend(zip((left + cols).tolist(), (bottom - rows).tolist()))
            x += glyph.advance
        if points:
            draw.point(points, fill=FORE)


def menu_size(menu: Menu, font: MenuFont) -> tuple[int, int]:
    """(width, height) of ``menu``'s box (freeglut's fghCalculateMenuBoxSize)."""
    arrow = font.width("_")
    widest = max((font.width(e.label) + (arrow if e.submenu is not None else 0) for e in menu.entries), default=0)
    return widest + 4 * BORDER, len(menu.entries) * ENTRY_HEIGHT + 2 * BORDER


@dataclass(eq=False)
class OpenMenu:
    """A menu shown now: its box in the program's window pixels (origin top left)."""

    menu: Menu
    x: int
    y: int
    width: int
    height: int
    highlight: int | None = None
    #: the submenu open from the highlighted entry
    child: OpenMenu | None = None

    def contains(self, x: int, y: int) -> bool:
        """(x, y) is over the box, its bevel included."""
        return self.x <= x < self.x + self.width and self.y <= y < self.y + self.height

    def entry_at(self, x: int, y: int) -> int | None:
        """The entry under (x, y), inside the bevel; None elsewhere."""
        lx, ly = x - self.x, y - self.y
        if BORDER <= lx < self.width - BORDER and BORDER <= ly < self.height - BORDER:
            return (ly - BORDER) // ENTRY_HEIGHT
        return None

    def entry_centre(self, index: int) -> tuple[int, int]:
        return self.x + self.width // 2, self.y + BORDER + index * ENTRY_HEIGHT + ENTRY_HEIGHT // 2

    def chain(self) -> list[OpenMenu]:
        """This menu and its open submenus, outermost first."""
        menus, m = [], self
        while m is not None:
            menus.append(m)
            m = m.child
        return menus


def render_menu(shown: OpenMenu, font: MenuFont) -> np.ndarray:
    """The picture of one open menu: (height, width, 4) uint8, row 0 at the top."""
    from PIL import Image, ImageDraw

    w, h, b = shown.width, shown.height, BORDER
    image = Image.new("RGB", (w, h), BACK)
    draw = ImageDraw.Draw(image)
    draw.polygon([(0, 0), (w, 0), (w - b, b), (b, b), (b, h - b), (0, h)], fill=BEVEL_LIGHT)
    draw.polygon([(w, 0), (w, h), (0, h), (b, h - b), (w - b, h - b), (w - b, b)], fill=BEVEL_DARK)
    draw.rectangle([b, b, w - b - 1, h - b - 1], fill=BACK)
    if shown.highlight is not None:
        top = shown.highlight * ENTRY_HEIGHT + b
        draw.rectangle([b, top, w - b - 1, top + ENTRY_HEIGHT - 1], fill=HIGHLIGHT_BACK)
    arrow = font.width("_")
    for i, entry in enumerate(shown.menu.entries):
        baseline = (i + 1) * ENTRY_HEIGHT - int(ENTRY_HEIGHT * 0.3 - b)
        font.draw(draw, 2 * b, baseline, entry.label)
        if entry.submenu is not None:
            x0, top = w - 2 - arrow, i * ENTRY_HEIGHT + b
            # GL fills the pixels whose centres are inside; Pillow's outline too: tip one in
            draw.polygon([(x0, top + 2 * b), (w - 3, top + (ENTRY_HEIGHT + b) // 2),
                          (x0, top + ENTRY_HEIGHT - b)], fill=FORE)
    rgba = np.full((h, w, 4), 255, np.uint8)
    rgba[..., :3] = np.asarray(image)
    return rgba


class MenuPopup:
    """The pop-up menus of one window.

    Args:
        menus: the session's menus (they decide what opening, closing and choosing do).
        bounds: the window's size in pixels, where menus must fit.
        on_error: receives an exception a menu action raised (the main loop ends with it).
        font: the labels' font.
    """

    def __init__(self, menus: MenuSystem, bounds: Callable[[], tuple[int, int]],
                 on_error: Callable[[BaseException], None], font: MenuFont | None = None) -> None:
        self.menus = menus
        self.bounds = bounds
        self.on_error = on_error
        self.font = font or MenuFont()
        self.root: OpenMenu | None = None
        #: the pictures changed since they were last shown
        self.dirty = False
        self.pointer = (0, 0)
        self._images: dict[int, tuple[tuple, np.ndarray]] = {}

    @property
    def wanted(self) -> bool:
        """A menu is open or could open (one is attached): frames must be kept."""
        return self.root is not None or bool(self.menus.attached)

    # -- events: each returns True when the menus used it -----------------------------------
    def button(self, button: int, pressed: bool, x: int, y: int) -> bool:
        """A mouse button changed (freeglut's fgCheckActiveMenu)."""
        self.pointer = (x, y)
        try:
            return self._button(button, pressed, x, y)
        except BaseException as error:  # noqa: BLE001 -- handed to the main loop, which re-raises it
            self.on_error(error)
            return True

    def motion(self, x: int, y: int) -> bool:
        """The pointer moved: with a menu open, only the highlight follows it."""
        self.pointer = (x, y)
        if self.root is None:
            return False
        try:
            self._check(self.root, x, y)
        except BaseException as error:  # noqa: BLE001
            self.on_error(error)
        return True

    def escape(self) -> bool:
        """Escape was typed: an open menu closes."""
        if self.root is None:
            return False
        try:
            self._close(*self.pointer)
        except BaseException as error:  # noqa: BLE001
            self.on_error(error)
        return True

    def _button(self, button: int, pressed: bool, x: int, y: int) -> bool:
        handled = chosen = False
        receiver = self._menu_under(x, y)
        if self.root is not None:
            target = receiver or self.root
            if self._check(target, x, y):
                entry = target.menu.entries[target.highlight]
                if entry.submenu is None:
                    self._choose(target.menu, entry, x, y)
                chosen = True
            elif pressed:
                self._close(x, y)
            handled = True
        if not chosen and pressed and receiver is None and 0 <= button < MENU_BUTTONS and button in self.menus.attached:
            w, h = self.bounds()
            if 0 < x < w and 0 < y < h:  # freeglut: strictly inside
                self._open(button, x, y)
                handled = True
        return handled

    def _menu_under(self, x: int, y: int) -> OpenMenu | None:
        """The open menu drawn on top at (x, y), None for the program's picture."""
        if self.root is None:
            return None
        return next((m for m in reversed(self.root.chain()) if m.contains(x, y)), None)

    # -- freeglut's menu state --------------------------------------------------------------
    def _open(self, button: int, x: int, y: int) -> None:
        menu = self.menus.open(button, x, y)
        w, h = menu_size(menu, self.font)
        bw, bh = self.bounds()
        mx, my = x, y
        if mx + w > bw:
            mx -= w
        if my + h > bh:
            my = max(my - h, 0)
        self.root = OpenMenu(menu, mx, my, w, h)
        self.dirty = True
        self._check(self.root, x, y)

    def _close(self, x: int, y: int) -> None:
        self.root = None
        self.dirty = True
        self.menus.close(x, y)

    def _choose(self, menu: Menu, entry: MenuEntry, x: int, y: int) -> None:
        self.root = None
        self.dirty = True
        self.menus.select(menu, entry, x, y)

    def _check(self, shown: OpenMenu, x: int, y: int) -> bool:
        """Update the highlights for the pointer at (x, y); True if it is over an
        entry of ``shown`` or of its open submenus (freeglut's fghCheckMenuStatus)."""
        if shown.child is not None and self._check(shown.child, x, y):
            return True
        index = shown.entry_at(x, y)
        if index is not None:
            if index != shown.highlight:
                shown.child = None
                shown.highlight = index
                self.dirty = True
            entry = shown.menu.entries[index]
            if entry.submenu is not None and shown.child is None:
                shown.child = self._place_submenu(shown, index, self.menus.menus[entry.submenu])
                self.dirty = True
                self._check(shown.child, x, y)
            return True
        if shown.highlight is not None and shown.child is None:
            shown.highlight = None
            self.dirty = True
        return False

    def _place_submenu(self, parent: OpenMenu, index: int, menu: Menu) -> OpenMenu:
        w, h = menu_size(menu, self.font)
        bw, bh = self.bounds()
        x, y = parent.x + parent.width, parent.y + index * ENTRY_HEIGHT
        if x + w > bw:
            x = parent.x - w
        if y + h > bh:
            y = max(y - (h - ENTRY_HEIGHT - 2 * BORDER), 0)
        return OpenMenu(menu, x, y, w, h)

    # -- scripted selections in a window ----------------------------------------------------
    def pick(self, pick: MenuPick, window: Any) -> None:
        """Perform ``pick`` with pointer events through ``window`` (a
        :class:`glfixed.contexts.window.Window`): press the button at the window's
        centre, move over each entry of the path, release on the last."""
        self.menus.resolve(pick)  # a bad path stops here, before anything opens
        w, h = self.bounds()
        x, y = w // 2, h // 2
        window.mouse_move(x, y)
        window.mouse_button(pick.button, True, x, y)
        shown = self.root
        for step in pick.path:
            if shown is None:
                break
            index = shown.menu.entries.index(find_entry(shown.menu, step))
            x, y = shown.entry_centre(index)
            window.mouse_move(x, y)
            shown = shown.child
        window.mouse_button(pick.button, False, x, y)

    # -- pictures ---------------------------------------------------------------------------
    def layers(self, origin: tuple[int, int] = (0, 0)) -> list[tuple[np.ndarray, int, int]]:
        """The open menus' pictures, outermost first, at window pixels (the
        program's pixels moved by ``origin``)."""
        if self.root is None:
            return []
        layers = []
        for shown in self.root.chain():
            key = (shown.menu.id, shown.width, shown.height, shown.highlight,
                   tuple((e.label, e.submenu is not None) for e in shown.menu.entries))
            cached = self._images.get(shown.menu.id)
            if cached is None or cached[0] != key:
                cached = (key, render_menu(shown, self.font))
                self._images[shown.menu.id] = cached
            layers.append((cached[1], shown.x + origin[0], shown.y + origin[1]))
        return layers
