# expect: render_unknown_view\.yaml:4:16: key 'render\.views': unknown view 'side' \(allowed: bev, chase\)
name: render_unknown_view
render:
  views: [bev, side]
