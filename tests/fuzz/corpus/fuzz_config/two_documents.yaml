robots:
  count: 2
---
robots:
  count: 3
