"""The host a run records (drivebench/environment.py): read from /proc/cpuinfo's text, compared field by field."""
from __future__ import annotations

from drivebench.environment import cpu_info, environment, environment_differences

CPUINFO = """processor\t: 0
vendor_id\t: AuthenticAMD
cpu family\t: 26
model\t\t: 2
model name\t: AMD EPYC
stepping\t: 1
flags\t\t: fpu sse2 avx2 fma avx512f avx512_bf16 avx512_vnni

processor\t: 1
model name\t: another core's entry
flags\t\t: sse2
"""


def test_the_cpu_is_its_first_entrys_model_with_family_model_and_stepping_and_the_float_flags():
    name, flags = cpu_info(CPUINFO)
    assert name == "AMD EPYC (cpu family 26, model 2, stepping 1)"
    assert flags == ["avx2", "fma", "avx512f", "avx512_vnni", "avx512_bf16"]   # CPU_FLAGS' order, no others
    assert cpu_info("") == ("", [])


def test_differences_name_each_field_and_library_that_differs():
    here = environment()
    assert here["libraries"]["numpy"] and environment_differences(here, here) == []
    other = {**here, "cpu_count": 64, "libraries": {**here["libraries"], "onnxruntime": "0.1"}}
    assert environment_differences(here, other) == [
        f"cpu_count: {here['cpu_count']} -> 64", f"onnxruntime: {here['libraries']['onnxruntime']} -> 0.1"]
    assert environment_differences(None, here) == [] and environment_differences(here, {}) == []
