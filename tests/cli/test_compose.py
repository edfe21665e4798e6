"""docker-compose.yml (issue 12): no default passwords, the API on 127.0.0.1 unless configured,
Redis with a password, access control on. Checked with Debian's ``docker-compose config``
(there is no Docker engine to run it).

Reference: the issue's finding "compose publishes the API on all interfaces with database
password hullab".
"""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]


def _config(env_file: Path | None) -> subprocess.CompletedProcess:
    exe = shutil.which("docker-compose")
    if exe is None:
        pytest.fail("docker-compose is not installed: apt-get install docker-compose", pytrace=False)
    args = [exe] + (["--env-file", str(env_file)] if env_file else []) + ["-f", str(ROOT / "docker-compose.yml"), "config"]
    env = {"PATH": "/usr/bin:/bin"}  # nothing of the caller's environment
    return subprocess.run(args, capture_output=True, text=True, env=env, cwd=ROOT)


def test_compose_refuses_to_start_without_passwords():
    r = _config(None)
    assert r.returncode != 0 and "HULLAB_DB_PASSWORD" in r.stderr


def test_compose_with_generated_passwords_is_locked_down(tmp_path):
    env_file = tmp_path / ".env"
    env_file.write_text(subprocess.run([sys.executable, str(ROOT / "scripts" / "compose_env.py")],
                                       capture_output=True, text=True, check=True).stdout)
    r = _config(env_file)
    assert r.returncode == 0, r.stderr
    config = yaml.safe_load(r.stdout)
    services = config["services"]
    db_password = services["postgres"]["environment"]["POSTGRES_PASSWORD"]
    assert len(db_password) >= 32 and db_password != "hullab"
    api = services["api"]
    assert api["environment"]["HULLAB_REQUIRE_AUTH"] == "true"
    assert f":{db_password}@" in api["environment"]["HULLAB_DATABASE_URL"]
    ports = api["ports"]
    assert all(str(p.get("host_ip", p) if isinstance(p, dict) else p).startswith("127.0.0.1") for p in ports), ports
    assert "--requirepass" in services["redis"]["command"]
    assert services["worker"]["environment"]["HULLAB_BROKER_URL"].startswith("redis://:")
