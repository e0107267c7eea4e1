"""The lighting lab: the viewer's live panel over the GL state and the pixel inspector.

* :mod:`glfixed.lab.inspector`: how one pixel's colour was made, term by term,
  re-evaluated with the CPU reference's equations (no panel library needed);
* :mod:`glfixed.lab.report`: the same as a text table (``glfixed explain``);
* :mod:`glfixed.lab.controls`: the panel's sections as plain data over
  :class:`glfixed.tracker.overrides.Overrides` (what the program set, what is forced);
* :mod:`glfixed.lab.markers`: where a light's marker is drawn, and dragging it;
* :mod:`glfixed.lab.panel`: the Dear ImGui panel (``pip install 'glfixed[viewer]'``).
"""
