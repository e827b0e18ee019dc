"""What the ego does against what it touches (anything but a sidewalk): the one home of the choice,
imported by the world, the runner, collection and the command line (cheap: no simulator import).

- pin: every physics tick in contact multiplies its speed by 0.2, so once in contact it can neither
  push through nor roll away, creeping into it at a few cm/s under throttle (every run up to
  session 12, the default until session 13);
- slide: an impact slows it once per object (x 0.2, as NPCs are stopped once); while in contact
  the part of a tick's move that takes it deeper into a vehicle or a layout object is pushed back
  out along the contact's normal, the part across it is kept: a car scraping a pole or brushing
  an oncoming car at a shallow angle slides along it, one nosed square into a wall stays.
"""
CONTACT_MODELS = ("pin", "slide")
DEFAULT_CONTACT_MODEL = "slide"   # since session 13 (docs/world.md); every run before drove `pin`
BEFORE_CONTACT_MODELS = "pin"   # what runs and datasets recorded before the option drove with
NOT_SOLID = frozenset({"sidewalk"})   # layout the ego drives over (a kerb): it neither holds nor stops it
