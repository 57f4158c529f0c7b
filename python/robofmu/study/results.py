"""Where a study's rows go: Parquet part files while it runs (each written to a temporary
name, then renamed, so an interrupted study leaves only whole parts), one Parquet file of
every row, in run order, when it ends.

    <out>/<name>.parts/part-<k>.parquet   while running, read back by --resume
    <out>/<name>.parquet                  at the end; the parts are removed
"""
import glob
import os
import shutil

import pyarrow as pa
import pyarrow.parquet as pq

from .spec import StudyError


def schema(study):
    fields = [pa.field("run", pa.int64())]
    fields += [pa.field(p.name, pa.float64()) for p in study.parameters]
    fields += [pa.field(q.column, pa.list_(pa.float64()) if q.stat == "series" else pa.float64())
               for q in study.keep]
    fields += [pa.field("status", pa.string()), pa.field("message", pa.string()),
               pa.field("time_reached", pa.float64()), pa.field("wall_time", pa.float64())]
    return pa.schema(fields, metadata={"robofmu.study": study.name,
                                       "robofmu.study.digest": study.digest})


def _write(table, path):
    tmp = path + ".tmp"
    pq.write_table(table, tmp)
    os.replace(tmp, path)


class Store:
    def __init__(self, out, study):
        self.study = study
        self.schema = schema(study)
        self.path = os.path.join(out, f"{study.name}.parquet")
        self.parts = os.path.join(out, f"{study.name}.parts")
        self.count = 0

    def _read(self, path):
        t = pq.read_table(path)
        digest = (t.schema.metadata or {}).get(b"robofmu.study.digest", b"").decode()
        if digest != self.study.digest:
            raise StudyError(f"{path} holds rows of another version of study {self.study.name!r} "
                             "(the study file or its FMU/system changed): remove it to start over")
        return t

    def open(self, resume):
        """The run indices already done (resume), after checking they belong to this study."""
        os.makedirs(os.path.dirname(self.path) or ".", exist_ok=True)
        if os.path.isdir(self.parts) and not resume:
            raise StudyError(f"{self.parts} holds an interrupted run of this study: continue it "
                             "with --resume, or remove it to start over")
        done = set()
        if resume:
            tables = [self._read(p) for p in sorted(glob.glob(os.path.join(self.parts, "part-*.parquet")))]
            if not tables and os.path.isfile(self.path):
                tables = [self._read(self.path)]
            for t in tables:
                done.update(t.column("run").to_pylist())
            self.count = len(tables)
            if os.path.isfile(self.path) and not glob.glob(os.path.join(self.parts, "part-*")):
                # A finished study: its rows become the first part, so that finish() rewrites it.
                os.makedirs(self.parts, exist_ok=True)
                shutil.copyfile(self.path, os.path.join(self.parts, "part-000000.parquet"))
                self.count = 1
        return done

    def append(self, rows):
        if not rows:
            return
        os.makedirs(self.parts, exist_ok=True)
        _write(pa.Table.from_pylist(rows, schema=self.schema),
               os.path.join(self.parts, f"part-{self.count:06d}.parquet"))
        self.count += 1

    def finish(self):
        """Every row once, sorted by run, into <name>.parquet; the parts removed."""
        paths = sorted(glob.glob(os.path.join(self.parts, "part-*.parquet")))
        table = pa.concat_tables([self._read(p) for p in paths]) if paths else self.schema.empty_table()
        runs = table.column("run").to_pylist()
        first = {}
        for i, r in enumerate(runs):
            first.setdefault(r, i)
        table = table.take(sorted(first.values(), key=lambda i: runs[i]))
        _write(table.replace_schema_metadata(self.schema.metadata), self.path)
        shutil.rmtree(self.parts, ignore_errors=True)
        return table
