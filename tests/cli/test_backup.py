"""``hullab db backup`` / ``hullab db restore`` (issue 12, "a documented backup and restore"):
a hull stored, backed up, deleted, restored: it is back, exactly; a file that is not a backup
is refused and the database left as it was.
"""

from __future__ import annotations

from hullab.cli import main
from hullab.config import Settings
from hullab.db.hulls import add_hull, hull_count
from hullab.db.models import HullRecord
from hullab.db.session import Database
from hullab.services.hulls import get_hull
from tests.conftest import box_hull


def test_backup_delete_restore(tmp_path, capsys):
    data = tmp_path / "data"
    settings = Settings(data_dir=data, seed_demo_hulls=False)
    settings.ensure_data_dir()
    database = Database(settings.database_url)
    database.init_schema()
    with database.session() as session:
        hull_id = add_hull(session, box_hull(), "test:box").id
        session.commit()
        original = get_hull(session, hull_id).to_dict()
    backup = tmp_path / "hullab-backup.sqlite"
    assert main(["db", "backup", str(backup), "--data-dir", str(data)]) == 0
    assert main(["db", "backup", str(backup), "--data-dir", str(data)]) == 2  # never overwrites
    with database.session() as session:
        session.delete(session.get(HullRecord, hull_id))
        session.commit()
        assert hull_count(session) == 0
    database.dispose()

    not_a_backup = tmp_path / "junk.sqlite"
    not_a_backup.write_bytes(b"not sqlite at all")
    assert main(["db", "restore", str(not_a_backup), "--data-dir", str(data)]) == 2
    assert main(["db", "restore", str(backup), "--data-dir", str(data)]) == 0
    database = Database(settings.database_url)
    with database.session() as session:
        assert hull_count(session) == 1 and get_hull(session, hull_id).to_dict() == original
    database.dispose()
    assert "not a hullab SQLite backup" in capsys.readouterr().err
