"""Print a docker-compose ``.env`` with freshly generated passwords (compose has no defaults):

    python3 scripts/compose_env.py > .env
"""

import secrets

print(f"HULLAB_DB_PASSWORD={secrets.token_hex(24)}")
print(f"HULLAB_REDIS_PASSWORD={secrets.token_hex(24)}")
print("# HULLAB_PUBLISH=0.0.0.0           # publish the API beyond this machine (default 127.0.0.1)")
print("# HULLAB_ALLOWED_HOSTS=hullab.example.org,localhost,127.0.0.1")
