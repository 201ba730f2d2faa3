"""The catalog's schema, as numbered migrations: entry ``i`` upgrades a catalog from version ``i`` to
``i + 1``, in one transaction with its ``schema_version`` row (``catalog.Catalog._migrate``). A
released entry is never edited: a change is a new entry.
"""

SCHEMA_VERSION = 8

# Each entry upgrades the schema from version i to i + 1. Never edit a released entry.
MIGRATIONS: list[str] = [
    """
    CREATE TABLE episodes (
        uid VARCHAR PRIMARY KEY,
        dataset VARCHAR NOT NULL,
        task VARCHAR NOT NULL,
        instruction VARCHAR NOT NULL,
        variation VARCHAR NOT NULL,
        level VARCHAR NOT NULL CHECK (level IN ('L0', 'L1', 'L2', 'L3', 'L4')),
        seed BIGINT NOT NULL,
        env_id VARCHAR NOT NULL,
        env_kwargs JSON NOT NULL,
        source VARCHAR NOT NULL CHECK (source IN ('demo', 'rollout')),
        run_id VARCHAR NOT NULL,
        success BOOLEAN NOT NULL,
        failure_reason VARCHAR,
        failed_step INTEGER,
        predicate VARCHAR NOT NULL,
        frames INTEGER NOT NULL,
        fps INTEGER NOT NULL,
        sidecar_path VARCHAR NOT NULL,
        sidecar_sha256 VARCHAR NOT NULL,
        created_at TIMESTAMP NOT NULL,
        episode_index INTEGER
    );
    CREATE TABLE datasets (
        name VARCHAR PRIMARY KEY,
        path VARCHAR NOT NULL,
        version VARCHAR NOT NULL,
        episodes INTEGER NOT NULL,
        frames INTEGER NOT NULL,
        updated_at TIMESTAMP NOT NULL
    );
    CREATE TABLE runs (
        run_id VARCHAR PRIMARY KEY,
        kind VARCHAR NOT NULL,
        config JSON NOT NULL,
        status VARCHAR NOT NULL,
        started_at TIMESTAMP NOT NULL,
        finished_at TIMESTAMP
    );
    """,
    # v2: the affordance memory bank, the object/part identity of episodes, and the views
    """
    ALTER TABLE episodes ADD COLUMN instance VARCHAR DEFAULT '';
    ALTER TABLE episodes ADD COLUMN part VARCHAR DEFAULT '';
    ALTER TABLE episodes ADD COLUMN category VARCHAR DEFAULT '';
    ALTER TABLE episodes ADD COLUMN articulation VARCHAR DEFAULT '';
    CREATE TABLE affordance_memory (
        uid VARCHAR PRIMARY KEY,
        source_episode VARCHAR NOT NULL,
        dataset VARCHAR NOT NULL,
        task VARCHAR NOT NULL,
        variation VARCHAR NOT NULL,
        object VARCHAR NOT NULL,
        category VARCHAR NOT NULL,
        part VARCHAR NOT NULL,
        articulation VARCHAR NOT NULL CHECK (articulation IN ('prismatic', 'revolute')),
        contact_point_world FLOAT[3] NOT NULL,
        contact_point_part FLOAT[3] NOT NULL,
        trajectory FLOAT[3][] NOT NULL,
        crop_ref VARCHAR NOT NULL,
        cloud_ref VARCHAR NOT NULL,
        embedding FLOAT[] NOT NULL,
        embedding_dim INTEGER NOT NULL,
        embedder VARCHAR NOT NULL,
        embedder_version VARCHAR NOT NULL,
        inserted_at TIMESTAMP NOT NULL,
        source_run VARCHAR NOT NULL,
        origin VARCHAR NOT NULL CHECK (origin IN ('demo', 'rollout'))
    );
    CREATE VIEW memory_growth AS
        SELECT articulation AS bucket, inserted_at, source_run, origin, uid,
               row_number() OVER (PARTITION BY articulation ORDER BY inserted_at, uid) AS bucket_size
        FROM affordance_memory;
    CREATE VIEW success_by_level AS
        SELECT source, level, count(*) AS episodes, sum(success::INTEGER) AS successes,
               avg(success::INTEGER) AS success_rate
        FROM episodes GROUP BY source, level;
    CREATE VIEW success_by_task AS
        SELECT source, task, level, count(*) AS episodes, sum(success::INTEGER) AS successes,
               avg(success::INTEGER) AS success_rate
        FROM episodes GROUP BY source, task, level;
    CREATE VIEW failures AS
        SELECT uid, dataset, source, run_id, task, variation, level, seed, failure_reason, failed_step,
               frames, sidecar_path
        FROM episodes WHERE NOT success;
    CREATE VIEW generation_yield AS
        SELECT dataset, run_id, variation, count(*) AS attempts, sum(success::INTEGER) AS successes,
               avg(success::INTEGER) AS yield, sum(CASE WHEN success THEN frames ELSE 0 END) AS stored_frames
        FROM episodes WHERE source = 'demo' GROUP BY dataset, run_id, variation;
    """,
    # v3: where a run keeps its outputs and its headline metrics (training: final loss, steps, …)
    """
    ALTER TABLE runs ADD COLUMN path VARCHAR DEFAULT '';
    ALTER TABLE runs ADD COLUMN metrics JSON DEFAULT '{}';
    """,
    # v4: what was published where (``artibench publish``); never a token
    """
    CREATE TABLE publications (
        repo_id VARCHAR NOT NULL,
        endpoint VARCHAR NOT NULL,
        kind VARCHAR NOT NULL CHECK (kind IN ('dataset', 'results')),
        source VARCHAR NOT NULL,
        source_version VARCHAR NOT NULL,
        commit_oid VARCHAR NOT NULL,
        tag VARCHAR,
        files INTEGER NOT NULL,
        bytes BIGINT NOT NULL,
        card_sha256 VARCHAR NOT NULL,
        code_version VARCHAR NOT NULL,
        published_at TIMESTAMP NOT NULL,
        PRIMARY KEY (repo_id, endpoint)
    );
    """,
    # v5: tracked pipelines (``artibench run``): one row per pipeline run, one per stage of it
    """
    CREATE TABLE pipeline_runs (
        run_id VARCHAR PRIMARY KEY,
        name VARCHAR NOT NULL,
        experiment_path VARCHAR NOT NULL,
        experiment_sha256 VARCHAR NOT NULL,
        source_hash VARCHAR NOT NULL,
        code_version VARCHAR NOT NULL,
        status VARCHAR NOT NULL,
        started_at TIMESTAMP NOT NULL,
        finished_at TIMESTAMP
    );
    CREATE TABLE pipeline_stages (
        run_id VARCHAR NOT NULL,
        stage VARCHAR NOT NULL,
        position INTEGER NOT NULL,
        key VARCHAR NOT NULL,
        inputs JSON NOT NULL,
        status VARCHAR NOT NULL CHECK (status IN ('running', 'finished', 'failed', 'cached')),
        output_ref VARCHAR,
        output_hash VARCHAR,
        outputs JSON,
        metrics JSON,
        started_at TIMESTAMP NOT NULL,
        finished_at TIMESTAMP,
        seconds DOUBLE,
        PRIMARY KEY (run_id, stage)
    );
    """,
    # v6: a token replaced in the same transaction as every change to ``affordance_memory``, so a
    # reader holding a snapshot of the memory knows with one point read whether it is still current
    """
    CREATE TABLE memory_revision (token VARCHAR NOT NULL, changed_at TIMESTAMP NOT NULL);
    INSERT INTO memory_revision VALUES (uuid()::VARCHAR, now());
    """,
    # v7: success after any action (NULL: not recorded) and a predicate that held at reset (such an
    # episode is stored as failed)
    """
    ALTER TABLE episodes ADD COLUMN success_any BOOLEAN;
    ALTER TABLE episodes ADD COLUMN success_at_reset BOOLEAN DEFAULT false;
    """,
    # v8: trained policies published as Hub model repos (``publish --checkpoint``): kind ``model``.
    # DuckDB cannot change a CHECK constraint in place, so the table is rebuilt with its rows.
    """
    CREATE TABLE publications_v8 (
        repo_id VARCHAR NOT NULL,
        endpoint VARCHAR NOT NULL,
        kind VARCHAR NOT NULL CHECK (kind IN ('dataset', 'results', 'model')),
        source VARCHAR NOT NULL,
        source_version VARCHAR NOT NULL,
        commit_oid VARCHAR NOT NULL,
        tag VARCHAR,
        files INTEGER NOT NULL,
        bytes BIGINT NOT NULL,
        card_sha256 VARCHAR NOT NULL,
        code_version VARCHAR NOT NULL,
        published_at TIMESTAMP NOT NULL,
        PRIMARY KEY (repo_id, endpoint)
    );
    INSERT INTO publications_v8 SELECT * FROM publications;
    DROP TABLE publications;
    ALTER TABLE publications_v8 RENAME TO publications;
    """,
]
