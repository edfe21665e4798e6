# hullab API and worker image (the same image runs either; see docker-compose.yml).
FROM python:3.11-slim

ENV PYTHONDONTWRITEBYTECODE=1 PYTHONUNBUFFERED=1 PIP_NO_CACHE_DIR=1
WORKDIR /app

# Chromium prints the PDF reports (issue 13); fonts so that their text is real text.
RUN apt-get update && apt-get install -y --no-install-recommends chromium fonts-dejavu-core \
    && rm -rf /var/lib/apt/lists/*

# Dependencies first, so that editing code does not reinstall them.
COPY pyproject.toml README.md ./
COPY backend ./backend
COPY worker ./worker
COPY frontend ./frontend
RUN pip install -e '.[postgres,redis]'

RUN useradd --create-home --uid 1000 hullab
USER hullab
ENV HULLAB_DATA_DIR=/home/hullab/data
EXPOSE 8000
CMD ["hullab", "api", "--host", "0.0.0.0", "--port", "8000"]
