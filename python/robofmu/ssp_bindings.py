"""The inline parameter bindings of an SSD component (fmpy.ssp's reading of ssd:ParameterBindings),
as Python values: a float for ssv:Real, a bool for ssv:Boolean. Shared by the study tool and the
co-simulation masters of packaging/cosim_masters.py."""


def _value(component, p):
    if p.type == "Boolean":
        # xs:boolean
        if p.value not in ("true", "false", "1", "0"):
            raise ValueError(f"{component}.{p.name}: {p.value!r} is no xs:boolean")
        return p.value in ("true", "1")
    return float(p.value)


def component_bindings(component):
    """{variable: value} of the parameter bindings of `component` (an fmpy.ssp element)."""
    return {p.name: _value(component.name, p) for b in component.parameterBindings
            for ps in b.parameterValues for p in ps.parameters}
