"""Recipe overrides given as a dict or a list, as the command line's --set strings."""


def _value_text(value):
    # TOML spelling of Python values (the loader reads a value as TOML, and as
    # a plain string if it is not valid TOML, as for --set).
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    return str(value)


def override_strings(set_=None):
    """["key=value", ...] from None, a dict {"impact.v0": 5} or a list ["impact.v0=5"]."""
    if set_ is None:
        return []
    if isinstance(set_, dict):
        return [f"{key}={_value_text(value)}" for key, value in set_.items()]
    if isinstance(set_, str):
        return [set_]
    return [str(item) for item in set_]
