format: mllm-search.scenario/1
id: office-complete-05
title: An intern's first day, from onboarding to shadowing
environment: office
schedule_type: complete
start_time: "09:40"
time_limit_min: 45
robot_start: {region: back_lobby}
query: >-
  Find Chloe Martin, the new intern on her first day, a young woman in a white blouse with a
  green lanyard and a backpack, and give her the welcome kit.
target:
  name: Chloe Martin
  appearance: {role: intern, clothing: white blouse, accessories: [green lanyard, backpack]}
  itinerary:
    - {region: reception_area, from: "08:45", to: "08:58", activity: badge pickup, near: reception desk}
    - {region: meeting_rooms_central, from: "09:00", to: "09:58", activity: onboarding session with HR, near: table}
    - {region: cubicles_west, from: "10:02", to: "12:00", activity: shadowing her mentor, near: desk}
user_schedule:
  - "08:45-09:00 badge pickup at the Reception Area"
  - "09:00-10:00 onboarding session with HR in the Central Meeting Rooms"
  - "10:00-12:00 shadowing her mentor Sara Quinn at the West Cubicles"
  - "12:00-13:00 welcome lunch in the Cafeteria"
database:
  - "Central Meeting Rooms booked 09:00-10:00 by HR (Aisha Rahman): new starter onboarding, attendees Chloe Martin, Jonas Eriksen."
  - "Visitor log 08:47: temporary badge issued to Chloe Martin (intern)."
  - "Mentor list: Chloe Martin is mentored by Sara Quinn, West Cubicles."
  - "Fire alarm test planned for Thursday 11:00, not today."
distractors:
  - name: Jonas Eriksen
    appearance: {role: intern, clothing: white shirt, accessories: [green lanyard]}
    itinerary:
      - {region: meeting_rooms_central, from: "09:00", to: "09:58", activity: onboarding session, near: chair}
      - {region: cubicles_east, from: "10:02", to: "12:00", activity: shadowing, near: desk}
  - name: Lily Zhou
    appearance: {role: intern, clothing: white blouse, accessories: [glasses]}
    itinerary:
      - {region: open_cubicles, from: "09:00", to: "12:00", activity: data entry, near: computer}
  - name: Aisha Rahman
    appearance: {role: manager, clothing: green cardigan, accessories: [headscarf]}
    itinerary:
      - {region: meeting_rooms_central, from: "09:00", to: "10:00", activity: running the onboarding, near: whiteboard}
      - {region: meeting_rooms_south, from: "10:05", to: "11:00", activity: interview}
  - name: Sara Quinn
    appearance: {role: employee, clothing: beige cardigan}
    itinerary:
      - {region: cubicles_west, from: "09:00", to: "12:00", activity: desk work, near: desk}
rationale: >-
  At 09:40 the complete schedule has Chloe in the onboarding session in the Central Meeting Rooms
  until 10:00; afterwards she walks to the West Cubicles to shadow Sara Quinn, so a late robot
  should follow her there. Lily Zhou is an intern in the same white blouse but with glasses and no
  lanyard or backpack.
