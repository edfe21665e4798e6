# Deployment: API + any number of Celery workers, Redis as broker, PostgreSQL as database.
#   python3 scripts/compose_env.py > .env      # generated passwords (none has a default)
#   docker-compose up -d --scale worker=4
#   docker-compose exec api hullab token create --workspace NAME   # last line: the token
# Every request needs that token (HULLAB_REQUIRE_AUTH); the API is published on 127.0.0.1 only
# unless HULLAB_PUBLISH says otherwise (then set HULLAB_ALLOWED_HOSTS to the names it is
# reached by). Workers may also run on other hosts: point HULLAB_DATABASE_URL and
# HULLAB_BROKER_URL at this host's postgres and redis.
x-hullab-env: &hullab-env
  HULLAB_DATABASE_URL: postgresql+psycopg://hullab:${HULLAB_DB_PASSWORD:?set HULLAB_DB_PASSWORD (python3 scripts/compose_env.py > .env)}@postgres:5432/hullab
  HULLAB_BROKER_URL: redis://:${HULLAB_REDIS_PASSWORD:?set HULLAB_REDIS_PASSWORD (python3 scripts/compose_env.py > .env)}@redis:6379/0
  HULLAB_SEED_DEMO_HULLS: "true"
  HULLAB_REQUIRE_AUTH: "${HULLAB_REQUIRE_AUTH:-true}"
  HULLAB_ALLOWED_HOSTS: "${HULLAB_ALLOWED_HOSTS:-localhost,127.0.0.1,::1}"
  HULLAB_CORS_ORIGINS: "${HULLAB_CORS_ORIGINS:-}"
  HULLAB_LOG_FORMAT: json

services:
  postgres:
    image: postgres:16
    environment:
      POSTGRES_USER: hullab
      POSTGRES_PASSWORD: ${HULLAB_DB_PASSWORD:?set HULLAB_DB_PASSWORD (python3 scripts/compose_env.py > .env)}
      POSTGRES_DB: hullab
    volumes:
      - postgres-data:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD-SHELL", "pg_isready -U hullab -d hullab"]
      interval: 5s
      timeout: 5s
      retries: 20
    restart: unless-stopped

  redis:
    image: redis:7
    command: ["redis-server", "--appendonly", "yes", "--requirepass", "${HULLAB_REDIS_PASSWORD:?set HULLAB_REDIS_PASSWORD}"]
    environment:
      REDISCLI_AUTH: ${HULLAB_REDIS_PASSWORD:?set HULLAB_REDIS_PASSWORD}
    healthcheck:
      test: ["CMD", "redis-cli", "ping"]
      interval: 5s
      timeout: 5s
      retries: 20
    restart: unless-stopped

  api:
    build: .
    image: hullab:latest
    environment:
      <<: *hullab-env
      # API processes on the one port (one Python process serves ~150 requests/s).
      HULLAB_API_PROCESSES: "${HULLAB_API_PROCESSES:-2}"
    # Migrate first (alembic upgrade head), then serve; workers never touch the schema.
    command: ["sh", "-c", "hullab db upgrade && exec hullab api --host 0.0.0.0 --port 8000"]
    ports:
      - "${HULLAB_PUBLISH:-127.0.0.1}:8000:8000"
    depends_on:
      postgres:
        condition: service_healthy
      redis:
        condition: service_healthy
    healthcheck:
      test: ["CMD", "python", "-c", "import urllib.request; urllib.request.urlopen('http://127.0.0.1:8000/api/v1/health', timeout=3)"]
      interval: 10s
      timeout: 5s
      retries: 10
    restart: unless-stopped

  worker:
    build: .
    image: hullab:latest
    environment: *hullab-env
    command: ["hullab", "worker", "--concurrency", "2"]
    depends_on:
      api:
        condition: service_healthy
      redis:
        condition: service_healthy
    stop_grace_period: 60s  # warm shutdown: let the running job finish
    restart: unless-stopped

volumes:
  postgres-data:
