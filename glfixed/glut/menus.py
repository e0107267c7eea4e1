"""GLUT menus as freeglut 3.4 keeps them: the menus, their entries, the current
menu, the menus attached to the window's buttons, and what a selection does.

Re-exported by :mod:`glfixed.glut`.  Menus get ids 1, 2, 3 ... in creation order
(never reused); items are numbered from 1 in each menu.  A new menu becomes the
current one; the entry and attach calls act on the current menu.  What freeglut
silently ignores, glfixed ignores (an unknown menu id or item number, no current
menu, a button other than left/middle/right); where freeglut stops the program
(changing menus while one is open, ``glutGetMenuData`` with no current menu, a
selection in a menu created without a callback) glfixed raises
:class:`~glfixed.errors.GlutError`.

A selection runs as freeglut runs it after a click: the menu closes (the
status callbacks see ``GLUT_MENU_NOT_IN_USE``), then the menu's callback gets
the entry's value with that menu current, and the previous current menu comes
back afterwards.  While status callbacks run, the current menu is the menu that
was opened (the top-level one), as in freeglut; so with a status callback
registered, a callback of a submenu sees the top-level menu as current too, and
after a menu was used the top-level menu stays current.

Scripted selections (``<MENU:...>`` in ``GLFIXED_GLUT_KEYS``, :class:`MenuPick`)
run the same steps without a pointer: open the menu attached to the button,
choose the entry, with the window's centre as the position the status callbacks
see for both calls.
"""

from __future__ import annotations

import operator
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, Protocol

from glfixed.errors import GlutError

GLUT_MENU_NOT_IN_USE = 0x0000
GLUT_MENU_IN_USE = 0x0001
GLUT_MENU_NUM_ITEMS = 0x012C

#: freeglut's FREEGLUT_MAX_MENUS: menus attach to buttons 0 (left), 1 (middle), 2 (right)
MENU_BUTTONS = 3
BUTTON_NAMES = {"LEFT": 0, "MIDDLE": 1, "RIGHT": 2}


@dataclass
class MenuEntry:
    """One item: a label and either a value for the callback or a submenu."""

    label: str
    value: int
    #: the submenu's id; None for a plain entry (freeglut's value of a submenu trigger is -1)
    submenu: int | None = None


@dataclass(eq=False)
class Menu:
    id: int
    callback: Callable[[int], Any] | None
    entries: list[MenuEntry] = field(default_factory=list)
    #: glutSetMenuData / glutGetMenuData
    data: Any = None
    #: glutMenuDestroyFunc
    destroy_callback: Callable[[], Any] | None = None


@dataclass(frozen=True)
class MenuPick:
    """A scripted selection: open the menu attached to ``button`` (0-2) and choose
    the entry at ``path``, each step an item number (from 1) or a label."""

    button: int
    path: tuple[int | str, ...]
    #: the token as written, for messages
    token: str


def parse_menu_pick(body: str) -> MenuPick:
    """``RIGHT:Shape/Teapot`` (the inside of ``<MENU:...>``) as a :class:`MenuPick`.

    Raises:
        ValueError: no such button, or an empty path.
    """
    token = f"<MENU:{body}>"
    button_name, sep, path_text = body.partition(":")
    if not sep or button_name.strip().upper() not in BUTTON_NAMES:
        raise ValueError(f"GLFIXED_GLUT_KEYS: {token}: write <MENU:LEFT|MIDDLE|RIGHT:item/item/...>")
    steps = path_text.split("/")
    if not path_text or any(step == "" for step in steps):
        raise ValueError(f"GLFIXED_GLUT_KEYS: {token}: the path names no entry (items are separated by '/')")
    path = tuple(int(step) if re.fullmatch(r"[0-9]+", step) else step for step in steps)
    return MenuPick(BUTTON_NAMES[button_name.strip().upper()], path, token)


class MenuSession(Protocol):
    """What :class:`MenuSystem` needs from GLUT's session (:class:`glfixed.glut.session.Session`)."""

    host: Any

    def call_function(self, fn: Callable, *args: Any) -> bool: ...


def _label(name: str, label: str | bytes) -> str:
    if isinstance(label, (bytes, bytearray)):
        return bytes(label).split(b"\0", 1)[0].decode("utf-8", "replace")
    if isinstance(label, str):
        return label.split("\0", 1)[0]
    raise TypeError(f"{name}: the label must be str or bytes, not {type(label).__name__}")


def _int(name: str, value: Any) -> int:
    try:
        v = operator.index(value)
    except TypeError:
        raise TypeError(f"{name}: {value!r} is not an int") from None
    return (v + 2**31) % 2**32 - 2**31  # a C int, as freeglut stores it


class MenuSystem:
    """This process's menus (one GLUT window, as glfixed.glut has)."""

    def __init__(self, session: MenuSession) -> None:
        self.session = session
        self.menus: dict[int, Menu] = {}
        self.last_id = 0
        self.current: Menu | None = None
        #: button -> menu attached to the window
        self.attached: dict[int, Menu] = {}
        #: the top-level menu open now (freeglut: a menu "in use")
        self.active: Menu | None = None
        self.state_callback: Callable[[int], Any] | None = None
        self.status_callback: Callable[[int, int, int], Any] | None = None

    # -- checks ---------------------------------------------------------------------
    def _not_in_use(self, name: str) -> None:
        if self.active is not None:
            raise GlutError(f"{name}: menus cannot change while a menu is in use "
                            "(freeglut stops the program here: 'Menu manipulation not allowed while menus in use')")

    def _has_window(self) -> bool:
        return getattr(self.session, "host", None) is not None

    def _entry(self, item: Any) -> MenuEntry | None:
        index = _int("menu item", item)
        assert self.current is not None
        if 1 <= index <= len(self.current.entries):
            return self.current.entries[index - 1]
        return None

    # -- the API ----------------------------------------------------------------------
    def create(self, callback: Callable[[int], Any] | None) -> int:
        if callback is not None and not callable(callback):
            raise TypeError(f"glutCreateMenu: {callback!r} is not callable")
        self._not_in_use("glutCreateMenu")
        self.last_id += 1
        menu = Menu(self.last_id, callback)
        self.menus[menu.id] = menu
        self.current = menu
        return menu.id

    def destroy(self, menu_id: int) -> None:
        menu = self.menus.get(_int("glutDestroyMenu", menu_id))
        if menu is None:
            return
        self._not_in_use("glutDestroyMenu")
        for button, attached in list(self.attached.items()):
            if attached is menu:
                del self.attached[button]
        for other in self.menus.values():
            for entry in other.entries:
                if entry.submenu == menu.id:
                    entry.submenu = None  # the trigger stays, as an entry of value -1
        if menu.destroy_callback is not None:
            saved, self.current = self.current, menu
            self.session.call_function(menu.destroy_callback)
            self.current = saved
        del self.menus[menu.id]
        if self.current is menu:
            self.current = None

    def get(self) -> int:
        return self.current.id if self.current is not None else 0

    def set(self, menu_id: int) -> None:
        menu = self.menus.get(_int("glutSetMenu", menu_id))
        if menu is not None:
            self.current = menu

    def add_entry(self, label: str | bytes, value: int) -> None:
        text, number = _label("glutAddMenuEntry", label), _int("glutAddMenuEntry", value)
        if self.current is None:
            return
        self._not_in_use("glutAddMenuEntry")
        self.current.entries.append(MenuEntry(text, number))

    def add_submenu(self, label: str | bytes, submenu: int) -> None:
        text, sub = _label("glutAddSubMenu", label), _int("glutAddSubMenu", submenu)
        if self.current is None:
            return
        self._not_in_use("glutAddSubMenu")
        if sub in self.menus:
            self.current.entries.append(MenuEntry(text, -1, sub))

    def change_to_entry(self, item: int, label: str | bytes, value: int) -> None:
        text, number = _label("glutChangeToMenuEntry", label), _int("glutChangeToMenuEntry", value)
        if self.current is None:
            return
        self._not_in_use("glutChangeToMenuEntry")
        entry = self._entry(item)
        if entry is not None:
            entry.label, entry.value, entry.submenu = text, number, None

    def change_to_submenu(self, item: int, label: str | bytes, submenu: int) -> None:
        text, sub = _label("glutChangeToSubMenu", label), _int("glutChangeToSubMenu", submenu)
        if self.current is None:
            return
        self._not_in_use("glutChangeToSubMenu")
        if sub not in self.menus:
            return
        entry = self._entry(item)
        if entry is not None:
            entry.label, entry.value, entry.submenu = text, -1, sub

    def remove_item(self, item: int) -> None:
        if self.current is None:
            return
        self._not_in_use("glutRemoveMenuItem")
        entry = self._entry(item)
        if entry is not None:
            self.current.entries.remove(entry)

    def attach(self, button: int) -> None:
        b = _int("glutAttachMenu", button)
        if not self._has_window() or self.current is None:
            return
        self._not_in_use("glutAttachMenu")
        if 0 <= b < MENU_BUTTONS:
            self.attached[b] = self.current

    def detach(self, button: int) -> None:
        b = _int("glutDetachMenu", button)
        if not self._has_window() or self.current is None:  # freeglut wants a current menu here too
            return
        self._not_in_use("glutDetachMenu")
        if 0 <= b < MENU_BUTTONS:
            self.attached.pop(b, None)

    def set_data(self, data: Any) -> None:
        if self.current is None:
            raise GlutError("glutSetMenuData: there is no current menu (freeglut dereferences a null menu here)")
        self.current.data = data

    def get_data(self) -> Any:
        if self.current is None:
            raise GlutError("glutGetMenuData: there is no current menu (freeglut dereferences a null menu here)")
        return self.current.data

    def set_destroy_callback(self, callback: Callable[[], Any] | None) -> None:
        if callback is not None and not callable(callback):
            raise TypeError(f"glutMenuDestroyFunc: {callback!r} is not callable")
        if self.current is not None:
            self.current.destroy_callback = callback

    def num_items(self) -> int:
        return len(self.current.entries) if self.current is not None else 0

    # -- the window going away, the main loop ending ----------------------------------
    def window_destroyed(self, x: int = 0, y: int = 0) -> None:
        """glutDestroyWindow: an open menu closes, the attachments go with the window."""
        if self.active is not None:
            self.close(x, y)
        self.attached.clear()

    def deinitialize(self) -> None:
        """glutMainLoop returned: freeglut destroys every menu (their destroy callbacks
        run) and numbers new ones from 1 again."""
        self.active = None
        for menu_id in list(self.menus):
            self.destroy(menu_id)
        self.last_id = 0
        self.current = None

    # -- using a menu -----------------------------------------------------------------
    def open(self, button: int, x: int, y: int) -> Menu:
        """The menu attached to ``button`` opens (at window position x, y)."""
        menu = self.attached[button]
        self._check_no_cycle(menu)
        self.active = menu
        self._status(GLUT_MENU_IN_USE, x, y, menu)
        return menu

    def close(self, x: int, y: int) -> None:
        """The open menu closes without a selection (pointer at x, y)."""
        menu, self.active = self.active, None
        if menu is not None:
            self._status(GLUT_MENU_NOT_IN_USE, x, y, menu)

    def select(self, menu: Menu, entry: MenuEntry, x: int, y: int) -> None:
        """``entry`` of ``menu`` (the open menu or one of its submenus) was chosen."""
        saved = self.current
        self.current = menu
        self.close(x, y)
        if menu.callback is None:
            raise GlutError(f"menu {menu.id} was created without a callback and an entry of it "
                            "was chosen (freeglut calls a null function here)")
        self.session.call_function(menu.callback, entry.value)
        self.current = saved if saved is not None and saved.id in self.menus else None

    def _status(self, state: int, x: int, y: int, menu: Menu) -> None:
        if self.state_callback is None and self.status_callback is None:
            return
        self.current = menu
        if self.state_callback is not None:
            self.session.call_function(self.state_callback, state)
        if self.status_callback is not None:
            self.session.call_function(self.status_callback, state, int(x), int(y))

    def _check_no_cycle(self, menu: Menu, path: tuple[int, ...] = ()) -> None:
        if menu.id in path:
            raise GlutError(f"menu {path[0]} contains itself through its submenus "
                            f"({' -> '.join(map(str, path + (menu.id,)))}); freeglut crashes opening it")
        for entry in menu.entries:
            if entry.submenu is not None:
                self._check_no_cycle(self.menus[entry.submenu], path + (menu.id,))

    def resolve(self, pick: MenuPick) -> tuple[Menu, MenuEntry]:
        """The menu and entry a scripted pick names.

        Raises:
            GlutError: no menu on that button, or the path names no entry.
        """
        name = {v: k.lower() for k, v in BUTTON_NAMES.items()}[pick.button]
        menu = self.attached.get(pick.button)
        if menu is None:
            raise GlutError(f"GLFIXED_GLUT_KEYS: {pick.token}: no menu is attached to the {name} button")
        for depth, step in enumerate(pick.path):
            entry = find_entry(menu, step)
            if entry is None:
                labels = ", ".join(repr(e.label) for e in menu.entries) or "none"
                raise GlutError(f"GLFIXED_GLUT_KEYS: {pick.token}: menu {menu.id} has no item {step!r} "
                                f"(its items, numbered from 1: {labels})")
            last = depth == len(pick.path) - 1
            if last and entry.submenu is not None:
                raise GlutError(f"GLFIXED_GLUT_KEYS: {pick.token}: {entry.label!r} opens a submenu; "
                                "name an entry inside it")
            if not last:
                if entry.submenu is None:
                    raise GlutError(f"GLFIXED_GLUT_KEYS: {pick.token}: {entry.label!r} is not a submenu")
                menu = self.menus[entry.submenu]
        return menu, entry

    def pick(self, pick: MenuPick, x: int, y: int) -> None:
        """Run a scripted selection: open, choose, as after a click at (x, y)."""
        menu, entry = self.resolve(pick)
        self.open(pick.button, x, y)
        self.select(menu, entry, x, y)


def find_entry(menu: Menu, step: int | str) -> MenuEntry | None:
    """Item ``step`` of ``menu``: a number from 1, or the first entry with that label."""
    if isinstance(step, int):
        return menu.entries[step - 1] if 1 <= step <= len(menu.entries) else None
    return next((e for e in menu.entries if e.label == step), None)


# -- the GLUT functions (glfixed.glut re-exports them) ------------------------------------

def session_menus() -> MenuSystem:
    """The menus of this process's GLUT session (:data:`glfixed.glut._session`)."""
    from glfixed import glut  # imported here: glfixed.glut imports this module

    return glut._session.menus


def glutCreateMenu(func: Callable[[int], Any] | None) -> int:
    """Create a menu whose selections call ``func(value)``; it becomes current. Returns its id."""
    return session_menus().create(func)


def glutDestroyMenu(menu: int) -> None:
    session_menus().destroy(menu)


def glutGetMenu() -> int:
    """The current menu's id, 0 if none."""
    return session_menus().get()


def glutSetMenu(menu: int) -> None:
    session_menus().set(menu)


def glutAddMenuEntry(label: str | bytes, value: int) -> None:
    session_menus().add_entry(label, value)


def glutAddSubMenu(label: str | bytes, submenu: int) -> None:
    session_menus().add_submenu(label, submenu)


def glutChangeToMenuEntry(item: int, label: str | bytes, value: int) -> None:
    session_menus().change_to_entry(item, label, value)


def glutChangeToSubMenu(item: int, label: str | bytes, submenu: int) -> None:
    session_menus().change_to_submenu(item, label, submenu)


def glutRemoveMenuItem(item: int) -> None:
    session_menus().remove_item(item)


def glutAttachMenu(button: int) -> None:
    session_menus().attach(button)


def glutDetachMenu(button: int) -> None:
    session_menus().detach(button)


def glutSetMenuData(data: Any) -> None:
    session_menus().set_data(data)


def glutGetMenuData() -> Any:
    return session_menus().get_data()


def glutMenuDestroyFunc(func: Callable[[], Any] | None) -> None:
    session_menus().set_destroy_callback(func)


def glutMenuStateFunc(func: Callable[[int], Any] | None) -> None:
    if func is not None and not callable(func):
        raise TypeError(f"glutMenuStateFunc: {func!r} is not callable")
    session_menus().state_callback = func


def glutMenuStatusFunc(func: Callable[[int, int, int], Any] | None) -> None:
    if func is not None and not callable(func):
        raise TypeError(f"glutMenuStatusFunc: {func!r} is not callable")
    session_menus().status_callback = func


__all__ = [name for name in dir() if name.startswith(("glut", "GLUT_"))]
