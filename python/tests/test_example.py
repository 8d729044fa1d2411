"""The example script of examples/ runs and draws its figure."""
import os
import subprocess
import sys

from conftest import SOURCE_DIR


def test_custom_law_example_runs(tmp_path):
    out = tmp_path / "custom_law.png"
    p = subprocess.run([sys.executable, str(SOURCE_DIR / "examples" / "custom_law.py"), str(out)],
                       capture_output=True, text=True, timeout=300, env=dict(os.environ))
    assert p.returncode == 0, p.stderr
    assert "custom: held" in p.stdout
    assert out.stat().st_size > 10000 and out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
