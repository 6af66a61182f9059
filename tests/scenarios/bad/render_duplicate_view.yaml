# expect: render_duplicate_view\.yaml:6:7: key 'render\.views': view 'bev' is listed twice
name: render_duplicate_view
render:
  views:
    - bev
    - bev
